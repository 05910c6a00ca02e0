package io.github.stpiwc.peers;

import static io.github.stpiwc.peers.PeerRuns.assertAlongPath;
import static io.github.stpiwc.peers.PeerRuns.assertRoads;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.peers.PeerCase.KnownDifference;
import io.github.stpiwc.peers.PeerRuns.Mode;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.DisplayName;

/**
 * LeuvenMapMatching's path cases (wannesm/LeuvenMapMatching tests/test_path.py and
 * test_nonemitting.py) on its small planar graphs, redrawn at 1 unit = 50 m, so that its
 * observation noise of 0.25 to 1 unit is GPS error of 12 to 50 m; its (y, x) coordinates are drawn
 * north and east. Each pair of neighbouring nodes is one road named by its two letters in
 * alphabetical order (oneway where the graph lists only one direction), so an expected node
 * sequence A, B, D is the road sequence AB, BD. Leuven gives no times: the traces are timed at
 * 15 m/s along the straight lines between fixes. Several of Leuven's tests run the same map and
 * trace with another matcher class or option; each such group is one case here.
 */
@DisplayName("LeuvenMapMatching's path cases")
class LeuvenPathCasesTest extends PeerSuite {

    private static final String P = "test_path.py ";
    private static final String NE = "test_nonemitting.py ";

    /** The trace of test_path.py begins before A, nearer the road to X than A-B. */
    private static final String STARTS_ON_XA = "the first two fixes lie before A, 18 and 14 m from XA "
            + "against 18 and 16 m from AB: TP starts on XA";

    @Override
    List<PeerCase> cases() {
        return List.of(
                l(P + "test_path1, test_path1_dist", "six_nodes", "path", "ABDEF"),
                l(P + "test_path2, test_path2_inc", "ten_nodes", "path", "ABDEF")
                        .differs(new KnownDifference(STARTS_ON_XA + ", as Leuven's DistanceMatcher does "
                                + "(test_path2_dist)", r -> assertRoads(roads("XABDEF"), r)), Mode.values()),
                l(P + "test_path2_dist", "ten_nodes", "path", "XABDEF"),
                // an outlier near C: the path goes to C and back to D
                l(P + "test_path_outlier", "ten_nodes", "path_outlier", "ABDCDEF")
                        .differs(new KnownDifference(STARTS_ON_XA + "; after the outlier near C it goes on along "
                                + "C-E, as Leuven's DistanceMatcher does (test_path_outlier_dist), not back to D",
                                r -> assertRoads(roads("XABDCEF"), r)), Mode.values()),
                // Leuven's own comment: smoothing the observation distances could eliminate the outlier
                l(P + "test_path_outlier_dist", "ten_nodes", "path_outlier", "ABDCEF")
                        .differs(new KnownDifference(STARTS_ON_XA,
                                r -> assertRoads(roads("XABDCEF"), r)), Mode.values()),
                l(P + "test_path3, test_path3_dist", "two_nodes", "path3", "EF"),
                l(P + "test_path4_dist_inc", "ten_nodes", "path4", "XABDEF"),
                // roads B-D and C-D are missing: A, B, C, then a jump to D, E, F
                PeerCase.of(P + "test_path4_dist_inc_missing", "leuven", "ten_nodes_missing", "path4", r -> {
                    assertRoads(List.of("AB", "BC", "DE", "EF"), r);
                    assertTrue(r.result().restarts() >= 1, "a jump from C to the disconnected D");
                }).differs(new KnownDifference("TP restarts only when nothing is reachable: within its 80 m "
                        + "radius it drags the path along B-C and C-Y (up to 78 m off) instead of jumping to D-E",
                        r -> {
                            assertRoads(List.of("AX", "AB", "BC", "CY", "EF"), r);
                            assertTrue(r.result().restarts() == 1, "one restart, onto E-F");
                        }), Mode.values()),
                // more nodes than observations: non-emitting states in Leuven
                l(NE + "test_path1, test_path1_inc, test_path1_dist", "ten_nodes", "nonemitting_path1", "XCDF"),
                l(NE + "test_path2, test_path2_dist, test_path2_incremental", "ten_nodes", "nonemitting_path2",
                        "XCDF"),
                l(NE + "test_path3_many_obs", "chain", "chain_many_obs", "ABCDEFGHI"),
                sparse(NE + "test_path3_few_obs_en, test_path3_few_obs_e", "chain", "chain_few_obs", "ABCDEFGHI"),
                sparse(NE + "test_path3_dist", "chain_transposed", "chain_transposed_few_obs", "ABCDEFGHI"));
    }

    /** A case whose fixes lie along every road of the expected node sequence. */
    private static PeerCase l(String source, String map, String trace, String nodes) {
        return PeerCase.of(source, "leuven", map, trace, r -> assertRoads(roads(nodes), r));
    }

    /** A case with three fixes for eight roads: the matched roads follow the expected path. */
    private static PeerCase sparse(String source, String map, String trace, String nodes) {
        return PeerCase.of(source, "leuven", map, trace, r -> assertAlongPath(roads(nodes), r));
    }

    /** The roads of a node sequence: A, B, D gives AB, BD (each named by its letters in order). */
    static List<String> roads(String nodes) {
        List<String> out = new ArrayList<>();
        for (int i = 0; i + 1 < nodes.length(); i++) {
            char a = nodes.charAt(i);
            char b = nodes.charAt(i + 1);
            out.add(a < b ? "" + a + b : "" + b + a);
        }
        return out;
    }
}
