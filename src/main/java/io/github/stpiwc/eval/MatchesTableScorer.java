package io.github.stpiwc.eval;

import io.github.stpiwc.InputException;
import io.github.stpiwc.gpx.MatchesCsv.Column;
import io.github.stpiwc.matching.SegmentChoice;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.Trajectory;
import java.io.IOException;
import java.io.Reader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.apache.commons.csv.CSVFormat;
import org.apache.commons.csv.CSVParser;
import org.apache.commons.csv.CSVRecord;

/**
 * Scores a {@code matches.csv} written by {@code match} (spec section 10) against the true route,
 * by the same rule as {@link Evaluator}: the table is the contract between matching and evaluation,
 * so any tool that writes it can be scored. The table holds no timings: times are reported as 0.
 */
public final class MatchesTableScorer {

    private MatchesTableScorer() {
    }

    private record WaySegment(long wayId, int segmentIndex) {
    }

    /** One row of the table: the point and its segment; the table holds no timing. */
    private record Row(GpsFix fix, RoadEdge segment) implements SegmentChoice {
        @Override
        public long nanos() {
            return 0;
        }
    }

    /** Per variant code, in table order, the thesis's table row. */
    public static Map<String, VariantScore> score(Path matchesCsv, RoadNetwork network, Trajectory trip,
                                                  GroundTruth truth) {
        Map<WaySegment, RoadEdge> byWaySegment = new HashMap<>();
        for (RoadEdge e : network.edges()) {
            byWaySegment.put(new WaySegment(e.wayId(), e.segmentIndex()), e);
        }
        Map<String, List<Row>> rows = new LinkedHashMap<>();
        CSVFormat format = CSVFormat.DEFAULT.builder().setHeader().setSkipHeaderRecord(true).get();
        try (Reader r = Files.newBufferedReader(matchesCsv); CSVParser p = CSVParser.parse(r, format)) {
            for (CSVRecord rec : p) {
                String variant = Column.VARIANT.of(rec);
                int index = Integer.parseInt(Column.INDEX.of(rec));
                if (index < 0 || index >= trip.size()) {
                    throw new InputException(matchesCsv, p.getCurrentLineNumber(), 0,
                            "index " + index + " is not a point of " + trip.source());
                }
                RoadEdge e = null;
                String way = Column.WAY_ID.of(rec);
                if (!way.isEmpty()) {
                    String segment = Column.SEGMENT_INDEX.of(rec);
                    e = byWaySegment.get(new WaySegment(Long.parseLong(way), Integer.parseInt(segment)));
                    if (e == null) {
                        throw new InputException(matchesCsv, p.getCurrentLineNumber(), 0,
                                "way " + way + " segment " + segment + " is not in the map");
                    }
                }
                rows.computeIfAbsent(variant, k -> new ArrayList<>()).add(new Row(trip.fixes().get(index), e));
            }
        } catch (IOException | IllegalArgumentException | IllegalStateException e) {
            throw new InputException(matchesCsv, 0, 0, "not a matches.csv table: " + e.getMessage(), e);
        }
        RouteJudge judge = new RouteJudge(truth, network);
        int[] nearestTrue = judge.nearestTrueSegments(trip);
        Map<String, VariantScore> out = new LinkedHashMap<>();
        for (Map.Entry<String, List<Row>> v : rows.entrySet()) {
            out.put(v.getKey(), Evaluator.score("", v.getKey(), judge, nearestTrue, v.getValue(), new ArrayList<>()));
        }
        return out;
    }
}
