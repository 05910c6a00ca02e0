package io.github.stpiwc.server.page;

import java.util.Locale;

/**
 * A box of longitude and latitude, as {@code /v1/roads?bbox=minLon,minLat,maxLon,maxLat} gives it
 * (GeoJSON's order).
 *
 * @param minLon west edge [deg], -180 .. 180
 * @param minLat south edge [deg], -90 .. 90
 * @param maxLon east edge [deg], at least {@code minLon}
 * @param maxLat north edge [deg], at least {@code minLat}
 */
record Bbox(double minLon, double minLat, double maxLon, double maxLat) {

    /** The longest parameter a message quotes whole [characters]. */
    private static final int QUOTED_CHARS = 60;

    /**
     * Reads a {@code bbox} parameter.
     *
     * @throws io.github.stpiwc.server.HttpProblem 400 naming the problem: missing, not four numbers,
     *                                             out of range, or edges the wrong way round
     */
    static Bbox parse(String text) {
        if (text == null || text.isBlank()) {
            throw Problems.badRequest(Problems.INVALID_QUERY, "bbox is missing: give bbox=minLon,minLat,maxLon,maxLat in degrees");
        }
        String[] parts = text.split(",", -1);
        if (parts.length != 4) {
            throw Problems.badRequest(Problems.INVALID_QUERY, "bbox must be four numbers minLon,minLat,maxLon,maxLat, got " + parts.length
                    + " value" + (parts.length == 1 ? "" : "s") + " in " + quote(text));
        }
        String[] names = {"minLon", "minLat", "maxLon", "maxLat"};
        double[] v = new double[4];
        for (int i = 0; i < 4; i++) {
            try {
                v[i] = Double.parseDouble(parts[i].trim());
            } catch (NumberFormatException e) {
                throw Problems.badRequest(Problems.INVALID_QUERY, "bbox " + names[i] + " is not a number: " + quote(parts[i]));
            }
            double limit = i % 2 == 0 ? 180 : 90;
            if (!(Math.abs(v[i]) <= limit)) {
                throw Problems.badRequest(Problems.INVALID_QUERY, "bbox " + names[i] + " " + parts[i].trim() + " is outside -" + (int) limit
                        + " .. " + (int) limit + " degrees");
            }
        }
        if (v[0] > v[2]) {
            throw Problems.badRequest(Problems.INVALID_QUERY, String.format(Locale.ROOT,
                    "bbox minLon %s is east of maxLon %s: give the west edge first", parts[0].trim(), parts[2].trim()));
        }
        if (v[1] > v[3]) {
            throw Problems.badRequest(Problems.INVALID_QUERY, String.format(Locale.ROOT,
                    "bbox minLat %s is north of maxLat %s: give the south edge first", parts[1].trim(),
                    parts[3].trim()));
        }
        return new Bbox(v[0], v[1], v[2], v[3]);
    }

    /** Whether a segment from (lon1, lat1) to (lon2, lat2) has a bounding box that meets this box. */
    boolean meetsBoxOf(double lon1, double lat1, double lon2, double lat2) {
        return Math.max(lon1, lon2) >= minLon && Math.min(lon1, lon2) <= maxLon
                && Math.max(lat1, lat2) >= minLat && Math.min(lat1, lat2) <= maxLat;
    }

    /** As GeoJSON writes a bbox: {@code [minLon, minLat, maxLon, maxLat]}. */
    double[] toArray() {
        return new double[] {minLon, minLat, maxLon, maxLat};
    }

    private static String quote(String value) {
        String v = value.length() > QUOTED_CHARS ? value.substring(0, QUOTED_CHARS) + "..." : value;
        StringBuilder sb = new StringBuilder("'");
        for (char c : v.toCharArray()) {
            sb.append(Character.isISOControl(c) ? '?' : c);
        }
        return sb.append('\'').toString();
    }
}
