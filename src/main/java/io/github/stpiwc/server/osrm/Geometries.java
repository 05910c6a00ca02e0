package io.github.stpiwc.server.osrm;

import io.github.stpiwc.server.Polyline;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.simplify.DouglasPeuckerSimplifier;

/** A matching's geometry, as OSRM writes it: an encoded polyline (5 or 6 decimals) or a GeoJSON LineString. */
final class Geometries {

    /** {@code overview=simplified} keeps the points a Douglas-Peucker pass at this tolerance keeps [deg], about 5 m. */
    static final double SIMPLIFY_DEG = 0.00005;

    private static final GeometryFactory JTS = new GeometryFactory();

    private Geometries() {
    }

    /** The line, {@code [lon, lat]} points [deg], in the form asked. */
    static Object write(List<double[]> line, OsrmQuery.Geometry form) {
        int n = line.size();
        if (form == OsrmQuery.Geometry.GEOJSON) {
            List<List<Double>> coords = new ArrayList<>(n);
            for (double[] c : line) {
                coords.add(List.of(OsrmAnswer.round(c[0], 6), OsrmAnswer.round(c[1], 6)));
            }
            Map<String, Object> g = new LinkedHashMap<>();
            g.put("coordinates", coords);
            g.put("type", "LineString");
            return g;
        }
        double[] lon = new double[n];
        double[] lat = new double[n];
        for (int i = 0; i < n; i++) {
            lon[i] = line.get(i)[0];
            lat[i] = line.get(i)[1];
        }
        return Polyline.encode(lon, lat, n, form == OsrmQuery.Geometry.POLYLINE6 ? 6 : 5);
    }

    /** The line with the points a Douglas-Peucker pass at {@link #SIMPLIFY_DEG} drops left out. */
    static List<double[]> simplified(List<double[]> line) {
        if (line.size() < 3) {
            return line;
        }
        Coordinate[] c = new Coordinate[line.size()];
        for (int i = 0; i < c.length; i++) {
            c[i] = new Coordinate(line.get(i)[0], line.get(i)[1]);
        }
        LineString s = (LineString) DouglasPeuckerSimplifier.simplify(JTS.createLineString(c), SIMPLIFY_DEG);
        List<double[]> out = new ArrayList<>(s.getNumPoints());
        for (Coordinate x : s.getCoordinates()) {
            out.add(new double[] {x.x, x.y});
        }
        return out.size() >= 2 ? out : line;
    }
}
