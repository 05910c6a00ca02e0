package io.github.stpiwc.eval;

import io.github.stpiwc.InputException;
import java.io.IOException;
import java.io.Reader;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.apache.commons.csv.CSVFormat;
import org.apache.commons.csv.CSVParser;
import org.apache.commons.csv.CSVRecord;

/**
 * The true driven route of a trip (the Kubička layout, {@code ground_truth_route.csv}): the
 * segments in travel order, as pairs of OSM node ids.
 *
 * @param source   the file it was read from
 * @param segments the route's segments in travel order
 */
public record GroundTruth(Path source, List<TrueSegment> segments) {

    /**
     * A segment of the true route.
     *
     * @param seq        position in the route
     * @param wayId      OSM way id
     * @param fromNodeId OSM node the route enters it at
     * @param toNodeId   OSM node the route leaves it at
     */
    public record TrueSegment(int seq, long wayId, long fromNodeId, long toNodeId) {
    }

    public GroundTruth {
        segments = List.copyOf(segments);
    }

    /** The unordered node pair {a, b}: a segment regardless of its direction. */
    public record NodePair(long low, long high) {
        public static NodePair of(long a, long b) {
            return new NodePair(Math.min(a, b), Math.max(a, b));
        }
    }

    /** The route's segments as unordered node pairs. */
    public Set<NodePair> nodePairs() {
        Set<NodePair> pairs = new HashSet<>();
        for (TrueSegment s : segments) {
            pairs.add(NodePair.of(s.fromNodeId, s.toNodeId));
        }
        return pairs;
    }

    /**
     * Reads {@code seq,arc_index,way_id,from_node_id,to_node_id,direction}; only {@code way_id},
     * {@code from_node_id} and {@code to_node_id} are required.
     */
    public static GroundTruth read(Path file) {
        List<TrueSegment> out = new ArrayList<>();
        CSVFormat format = CSVFormat.DEFAULT.builder().setHeader().setSkipHeaderRecord(true).setTrim(true).get();
        try (Reader r = Files.newBufferedReader(file); CSVParser p = CSVParser.parse(r, format)) {
            for (String col : new String[] {"way_id", "from_node_id", "to_node_id"}) {
                if (!p.getHeaderMap().containsKey(col)) {
                    throw new InputException(file, 1, 0, "no " + col + " column (columns found: "
                            + String.join(", ", p.getHeaderNames()) + ")");
                }
            }
            for (CSVRecord rec : p) {
                try {
                    out.add(new TrueSegment(out.size(), Long.parseLong(rec.get("way_id")),
                            Long.parseLong(rec.get("from_node_id")), Long.parseLong(rec.get("to_node_id"))));
                } catch (IllegalArgumentException e) {
                    throw new InputException(file, p.getCurrentLineNumber(), 0, "not a route row: " + rec);
                }
            }
        } catch (NoSuchFileException e) {
            throw new InputException(file, 0, 0, "no such file");
        } catch (IOException | java.io.UncheckedIOException e) {
            throw new InputException(file, 0, 0, "cannot read: " + e.getMessage(), e);
        }
        if (out.isEmpty()) {
            throw new InputException(file, 0, 0, "the route has no segment");
        }
        return new GroundTruth(file, out);
    }
}
