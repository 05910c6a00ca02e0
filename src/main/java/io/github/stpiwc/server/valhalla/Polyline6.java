package io.github.stpiwc.server.valhalla;

import io.github.stpiwc.server.Polyline;
import java.util.ArrayList;
import java.util.List;

/**
 * The encoded polyline at Valhalla's precision, 6 decimals (1e-6 deg), with points as Valhalla's
 * code here holds them, {@code {lat, lon}}: {@link Polyline} in that form.
 */
final class Polyline6 {

    private Polyline6() {
    }

    /** The polyline of points, each {@code {lat, lon}} [deg], rounded to 1e-6 deg. */
    static String encode(List<double[]> latLon) {
        int n = latLon.size();
        double[] lon = new double[n];
        double[] lat = new double[n];
        for (int i = 0; i < n; i++) {
            lat[i] = latLon.get(i)[0];
            lon[i] = latLon.get(i)[1];
        }
        return Polyline.encode(lon, lat, n, 6);
    }

    /**
     * The points of a polyline, each {@code {lat, lon}} [deg].
     *
     * @throws IllegalArgumentException when a character is outside the encoding's range ('?' to
     *                                  '~') or the text ends inside a number or a pair
     */
    static List<double[]> decode(String text) {
        double[][] d = Polyline.decode(text, 6, Integer.MAX_VALUE);
        List<double[]> out = new ArrayList<>(d[0].length);
        for (int i = 0; i < d[0].length; i++) {
            out.add(new double[] {d[1][i], d[0][i]});
        }
        return out;
    }
}
