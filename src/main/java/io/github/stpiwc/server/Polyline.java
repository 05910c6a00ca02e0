package io.github.stpiwc.server;

/**
 * Google's encoded polyline, as OSRM reads and writes coordinates: latitude then longitude, each the
 * difference from the point before, scaled by 10^precision (5 for {@code polyline}, 6 for
 * {@code polyline6}), in 5-bit chunks of printable ASCII (63 to 126).
 */
public final class Polyline {

    private Polyline() {
    }

    /** Thrown for a text that is no encoded polyline; the message says where it breaks. */
    public static final class Malformed extends IllegalArgumentException {
        Malformed(String message) {
            super(message);
        }
    }

    /**
     * Decodes a polyline into longitudes and latitudes [deg].
     *
     * @return {@code [lon[], lat[]]}; null when it holds more than {@code maxPoints} points
     * @throws Malformed at a character outside 63-126, a value cut short, or an odd count of values
     */
    public static double[][] decode(String text, int precision, int maxPoints) {
        double scale = Math.pow(10, precision);
        int n = text.length();
        double[] lon = new double[Math.min(maxPoints, n / 2 + 1)];
        double[] lat = new double[lon.length];
        int count = 0;
        long la = 0;
        long lo = 0;
        int i = 0;
        while (i < n) {
            long[] d = new long[2];
            for (int k = 0; k < 2; k++) {
                long result = 0;
                int shift = 0;
                int b;
                do {
                    if (i >= n) {
                        throw new Malformed("the polyline ends inside a value, at character " + i);
                    }
                    b = text.charAt(i++) - 63;
                    if (b < 0 || b > 63) {
                        throw new Malformed("character " + (i - 1) + " of the polyline is not one of its alphabet");
                    }
                    if (shift > 60) {
                        throw new Malformed("a value of the polyline is too long, at character " + (i - 1));
                    }
                    result |= (long) (b & 0x1f) << shift;
                    shift += 5;
                } while (b >= 0x20);
                d[k] = (result & 1) != 0 ? ~(result >> 1) : (result >> 1);
            }
            la += d[0];
            lo += d[1];
            if (count == lon.length) {
                return null;
            }
            lat[count] = la / scale;
            lon[count] = lo / scale;
            count++;
        }
        return new double[][] {java.util.Arrays.copyOf(lon, count), java.util.Arrays.copyOf(lat, count)};
    }

    /** Encodes longitudes and latitudes [deg] at a precision (5 or 6 decimals). */
    public static String encode(double[] lon, double[] lat, int n, int precision) {
        double scale = Math.pow(10, precision);
        StringBuilder b = new StringBuilder(n * 8);
        long pla = 0;
        long plo = 0;
        for (int i = 0; i < n; i++) {
            long la = Math.round(lat[i] * scale);
            long lo = Math.round(lon[i] * scale);
            put(b, la - pla);
            put(b, lo - plo);
            pla = la;
            plo = lo;
        }
        return b.toString();
    }

    private static void put(StringBuilder b, long v) {
        long s = v < 0 ? ~(v << 1) : v << 1;
        while (s >= 0x20) {
            b.append((char) ((0x20 | (s & 0x1f)) + 63));
            s >>= 5;
        }
        b.append((char) (s + 63));
    }
}
