package io.github.stpiwc.peers;

import io.github.stpiwc.peers.PeerRuns.Mode;
import io.github.stpiwc.peers.PeerRuns.Run;
import java.util.EnumMap;
import java.util.Map;

/**
 * One ported peer case: a drawn map, a drawn trace, what the peer expects, and, where TP does
 * otherwise, the known difference: why, and what TP does instead.
 *
 * @param source      the peer's file and test the case ports
 * @param peer        the fixture folder
 * @param map         the map's file name, without {@code .osm}
 * @param trace       the trace's file name, without {@code .csv}
 * @param expected    asserts the peer's expectation on a run
 * @param differences for each mode TP disagrees in: the reason and what TP does
 */
record PeerCase(String source, String peer, String map, String trace, Expectation expected,
                Map<Mode, KnownDifference> differences) {

    /** An assertion on a run. */
    @FunctionalInterface
    interface Expectation {
        void check(Run run);
    }

    /**
     * Where TP disagrees with the peer.
     *
     * @param reason one line: why TP does otherwise
     * @param tpDoes asserts what TP does instead
     */
    record KnownDifference(String reason, Expectation tpDoes) {
    }

    static PeerCase of(String source, String peer, String map, String trace, Expectation expected) {
        return new PeerCase(source, peer, map, trace, expected, Map.of());
    }

    /** The same case with a known difference in the given modes. */
    PeerCase differs(KnownDifference d, Mode... modes) {
        Map<Mode, KnownDifference> m = new EnumMap<>(Mode.class);
        m.putAll(differences);
        for (Mode mode : modes) {
            m.put(mode, d);
        }
        return new PeerCase(source, peer, map, trace, expected, m);
    }

    Run run(Mode mode) {
        return PeerRuns.run(peer, map, trace, mode);
    }

    @Override
    public String toString() {
        return source;
    }
}
