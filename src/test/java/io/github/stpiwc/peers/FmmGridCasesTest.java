package io.github.stpiwc.peers;

import static io.github.stpiwc.peers.PeerRuns.assertAlongPath;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.DisplayName;

/**
 * FMM's three trips on its 30-edge planar grid (cyang-kth/fmm test/data: network.gpkg, trips.csv,
 * mr.txt; test/fmm_test.cpp checks trip 1), redrawn at 1 unit = 100 m. FMM's edges are directed:
 * each pair of opposite edges is one two-way road, named {@code edges a,b}; an edge without its
 * opposite is a oneway road. OSM node ids are FMM's node ids. FMM gives no times: the trips are
 * timed at 15 m/s along the straight lines between fixes.
 *
 * <p>FMM reports two paths: opath, the edge of each fix, which is what our matcher outputs, so it
 * is asserted fix by fix, direction included; and cpath, the complete path, which has edges no fix
 * lies on, so it is asserted as a path the matched roads follow.
 */
@DisplayName("FMM's grid cases")
class FmmGridCasesTest extends PeerSuite {

    /** FMM's edges: id, source node, target node (network.gpkg). */
    private static final int[][] EDGES = {
        {1, 1, 2}, {2, 2, 1}, {3, 3, 1}, {4, 4, 3}, {5, 1, 5}, {6, 5, 1}, {7, 3, 6}, {8, 7, 8}, {9, 8, 7},
        {10, 5, 8}, {11, 8, 5}, {12, 6, 5}, {13, 5, 6}, {14, 6, 9}, {15, 9, 6}, {16, 10, 5}, {17, 5, 10},
        {18, 6, 11}, {19, 10, 11}, {20, 11, 12}, {21, 13, 10}, {22, 10, 13}, {23, 9, 12}, {24, 12, 9},
        {25, 9, 4}, {26, 4, 9}, {27, 14, 15}, {28, 15, 14}, {29, 16, 17}, {30, 17, 16}};

    @Override
    List<PeerCase> cases() {
        return List.of(
                trip("fmm_test.cpp \"fmm is tested\" / mr.txt trip 1", 1, List.of(2, 2, 13, 14, 23),
                        List.of(2, 5, 13, 14, 23)),
                trip("mr.txt trip 2", 2, List.of(25, 4, 3, 5, 17, 19), List.of(25, 4, 3, 5, 17, 19)),
                trip("mr.txt trip 3", 3, List.of(8, 11, 18, 18, 20, 24), List.of(8, 11, 13, 18, 20, 24)));
    }

    private static PeerCase trip(String source, int trip, List<Integer> opath, List<Integer> cpath) {
        return PeerCase.of(source, "fmm", "grid", "trip" + trip, r -> {
            List<String> expected = new ArrayList<>();
            List<String> actual = new ArrayList<>();
            for (int i = 0; i < opath.size(); i++) {
                int[] e = edge(opath.get(i));
                expected.add(road(e[0]) + " " + e[1] + ">" + e[2]);
                var p = r.points().get(i);
                actual.add(p.isMatched() ? p.segment().name() + " " + p.source().osmId() + ">" + p.target().osmId()
                        : "unmatched");
            }
            assertEquals(expected, actual, "FMM's opath, fix by fix");
            assertAlongPath(cpath.stream().map(FmmGridCasesTest::road).toList(), r);
        });
    }

    private static int[] edge(int id) {
        for (int[] e : EDGES) {
            if (e[0] == id) {
                return e;
            }
        }
        throw new IllegalArgumentException("no FMM edge " + id);
    }

    /** The road an edge belongs to: {@code edges a,b} for a pair, {@code edges a} for a oneway. */
    private static String road(int id) {
        int[] e = edge(id);
        List<Integer> pair = new ArrayList<>();
        for (int[] o : EDGES) {
            if ((o[1] == e[1] && o[2] == e[2]) || (o[1] == e[2] && o[2] == e[1])) {
                pair.add(o[0]);
            }
        }
        return "edges " + String.join(",", pair.stream().sorted().map(String::valueOf).toList());
    }
}
