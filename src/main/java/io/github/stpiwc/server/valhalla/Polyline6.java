package io.github.stpiwc.server.valhalla;

import java.util.ArrayList;
import java.util.List;

/**
 * Google's encoded polyline at Valhalla's precision, 6 decimals (1e-6 deg), latitude before
 * longitude in each pair.
 */
final class Polyline6 {

    private static final double SCALE = 1e6;

    private Polyline6() {
    }

    /**
     * The polyline of points, each {@code {lat, lon}} [deg], rounded to 1e-6 deg.
     */
    static String encode(List<double[]> latLon) {
        StringBuilder out = new StringBuilder(latLon.size() * 8);
        long lastLat = 0;
        long lastLon = 0;
        for (double[] p : latLon) {
            long lat = Math.round(p[0] * SCALE);
            long lon = Math.round(p[1] * SCALE);
            put(out, lat - lastLat);
            put(out, lon - lastLon);
            lastLat = lat;
            lastLon = lon;
        }
        return out.toString();
    }

    private static void put(StringBuilder out, long delta) {
        long v = delta < 0 ? ~(delta << 1) : delta << 1;
        while (v >= 0x20) {
            out.append((char) ((0x20 | (v & 0x1f)) + 63));
            v >>= 5;
        }
        out.append((char) (v + 63));
    }

    /**
     * The points of a polyline, each {@code {lat, lon}} [deg].
     *
     * @throws IllegalArgumentException when a character is outside the encoding's range ('?' to
     *                                  '~') or the text ends inside a number or a pair
     */
    static List<double[]> decode(String text) {
        List<double[]> out = new ArrayList<>(text.length() / 6 + 1);
        int[] at = {0};
        long lat = 0;
        long lon = 0;
        while (at[0] < text.length()) {
            lat += next(text, at);
            if (at[0] >= text.length()) {
                throw new IllegalArgumentException("the polyline ends inside a pair at " + at[0]);
            }
            lon += next(text, at);
            out.add(new double[] {lat / SCALE, lon / SCALE});
        }
        return out;
    }

    private static long next(String text, int[] at) {
        long v = 0;
        int shift = 0;
        while (true) {
            if (at[0] >= text.length()) {
                throw new IllegalArgumentException("the polyline ends inside a number at " + at[0]);
            }
            int c = text.charAt(at[0]++) - 63;
            if (c < 0 || c > 63 || shift > 60) {
                throw new IllegalArgumentException("not a polyline character at " + (at[0] - 1));
            }
            v |= (long) (c & 0x1f) << shift;
            shift += 5;
            if (c < 0x20) {
                break;
            }
        }
        return (v & 1) != 0 ? ~(v >> 1) : v >> 1;
    }
}
