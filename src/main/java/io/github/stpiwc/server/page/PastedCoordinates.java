package io.github.stpiwc.server.page;

import java.util.Locale;

/**
 * Coordinates pasted in the page, one fix a line as {@code lon,lat} (GeoJSON's order, degrees; a
 * comma, semicolon, tab or spaces between them), turned into the CSV the trip reader takes
 * ({@code longitude,latitude}, no times: TP and nearest match such a trip). Blank lines and lines
 * starting with {@code #} are skipped.
 */
final class PastedCoordinates {

    private PastedCoordinates() {
    }

    /**
     * The CSV of the pasted text.
     *
     * @param name what messages call the text
     * @throws io.github.stpiwc.server.HttpProblem 400 naming the first line that is not two numbers
     *                                             in range, or when no line holds a fix
     */
    static String toCsv(String name, String text) {
        StringBuilder csv = new StringBuilder("longitude,latitude\n");
        String[] lines = text.split("\r\n|\r|\n", -1);
        int fixes = 0;
        for (int i = 0; i < lines.length; i++) {
            String line = lines[i].strip();
            if (line.isEmpty() || line.startsWith("#")) {
                continue;
            }
            String[] parts = line.split("\\s*[,;\\t]\\s*|\\s+");
            if (parts.length != 2) {
                throw Problems.badRequest(Problems.INVALID_INPUT, name + ":" + (i + 1) + ": " + parts.length + " values, not two: give one "
                        + "fix a line as lon,lat (longitude first, degrees)");
            }
            double lon = number(name, i + 1, parts[0], "longitude");
            double lat = number(name, i + 1, parts[1], "latitude");
            if (!(Math.abs(lon) <= 180)) {
                throw Problems.badRequest(Problems.INVALID_INPUT, name + ":" + (i + 1) + ": longitude " + parts[0] + " is outside -180 .. 180");
            }
            if (!(Math.abs(lat) <= 90)) {
                throw Problems.badRequest(Problems.INVALID_INPUT, name + ":" + (i + 1) + ": latitude " + parts[1] + " is outside -90 .. 90"
                        + " (lon,lat: longitude first)");
            }
            csv.append(String.format(Locale.ROOT, "%s,%s%n", Double.toString(lon), Double.toString(lat)));
            fixes++;
        }
        if (fixes == 0) {
            throw Problems.badRequest(Problems.INVALID_INPUT, name + ": no coordinates: give one fix a line as lon,lat");
        }
        return csv.toString();
    }

    private static double number(String name, int line, String text, String what) {
        try {
            return Double.parseDouble(text);
        } catch (NumberFormatException e) {
            String shown = text.length() > 40 ? text.substring(0, 40) + "..." : text;
            throw Problems.badRequest(Problems.INVALID_INPUT, name + ":" + line + ": " + what + " '" + shown.replaceAll("\\p{Cntrl}", "?")
                    + "' is not a number");
        }
    }
}
