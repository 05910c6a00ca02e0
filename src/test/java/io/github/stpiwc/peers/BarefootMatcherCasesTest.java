package io.github.stpiwc.peers;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.peers.PeerCase.KnownDifference;
import io.github.stpiwc.peers.PeerRuns.Mode;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.DisplayName;

/**
 * Barefoot's map-matching case (bmwcarit/barefoot MatcherTest.java) on its 7-road synthetic map,
 * redrawn in lon/lat as given: road r is named {@code road r}; Barefoot's edge 2r is road r driven
 * in its node order, 2r+1 against it. Roads 3, 4 and 5 are oneway.
 */
@DisplayName("Barefoot's map-matching cases")
class BarefootMatcherCasesTest extends PeerSuite {

    @Override
    List<PeerCase> cases() {
        return List.of(
                // the last match of testShortenTurns: samples at 0, 60 and 180 s, matched to edges
                // 0, 2 and 10, i.e. roads 0, 1 and 5, each in its node order
                PeerCase.of("MatcherTest.java testShortenTurns (samples 1, 2, 4)", "barefoot", "seven_roads",
                        "shorten_turns", r -> {
                            assertEquals(Arrays.asList("road 0", "road 1", "road 5"),
                                    Arrays.asList(r.roadOf(0), r.roadOf(1), r.roadOf(2)));
                            assertTrue(r.inWayOrder(0) && r.inWayOrder(1) && r.inWayOrder(2), "edges 0, 2, 10");
                        })
                        .differs(new KnownDifference("the first two samples lie 111 m off every road, beyond "
                                + "TP's 80 m candidate radius (Barefoot searches 200 m)", r -> {
                                    assertEquals(Arrays.asList(null, null, "road 5"),
                                            Arrays.asList(r.roadOf(0), r.roadOf(1), r.roadOf(2)));
                                    assertTrue(r.inWayOrder(2), "road 5 in its node order");
                                }), Mode.values()));
    }
}
