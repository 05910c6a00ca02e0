package io.github.stpiwc.fleet;

/**
 * One matched point of one vehicle: a row of {@code matches.csv} with the vehicle in front.
 *
 * @param vehicleId the vehicle
 * @param timeMs    the event time of the matched fix [ms since the epoch]
 * @param ingestMs  wall-clock time the job read that fix [ms]; -1 when not known (read before a restart)
 * @param csv       the {@code matches.csv} columns as one CSV line, without the vehicle and the line break
 */
public record MatchRow(String vehicleId, long timeMs, long ingestMs, String csv) {

    /** The header of the output: {@code vehicle_id} and the {@code matches.csv} columns. */
    public static String header() {
        return "vehicle_id," + String.join(",", io.github.stpiwc.gpx.MatchesCsv.HEADER);
    }

    /** The output line, without the line break. */
    public String line() {
        return org.apache.commons.csv.CSVFormat.DEFAULT.format(vehicleId) + "," + csv;
    }
}
