package io.github.stpiwc.peers;

import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.stpiwc.peers.PeerCase.KnownDifference;
import io.github.stpiwc.peers.PeerRuns.Mode;
import io.github.stpiwc.peers.PeerRuns.Run;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * The two tests every peer's cases get, for TP offline and online: where TP agrees, the peer's
 * expectation holds; where it is a known difference, TP does what the difference says and the
 * peer's expectation still fails (so the test speaks up when TP comes to agree). A peer may have
 * no case of either kind.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
abstract class PeerSuite {

    /** The peer's ported cases. */
    abstract List<PeerCase> cases();

    Stream<Arguments> agreements() {
        return cases().stream().flatMap(c -> Stream.of(Mode.values())
                .filter(m -> !c.differences().containsKey(m))
                .map(m -> Arguments.of(c, m)));
    }

    Stream<Arguments> differences() {
        return cases().stream().flatMap(c -> c.differences().entrySet().stream()
                .map(e -> Arguments.of(c, e.getKey(), e.getValue().reason())));
    }

    @ParameterizedTest(name = "{0}, TP {1}", allowZeroInvocations = true)
    @MethodSource("agreements")
    void matchesAsThePeerExpects(PeerCase c, Mode mode) {
        c.expected().check(c.run(mode));
    }

    @ParameterizedTest(name = "{0}, TP {1}: known difference: {2}", allowZeroInvocations = true)
    @MethodSource("differences")
    void knownDifference(PeerCase c, Mode mode, String reason) {
        Run run = c.run(mode);
        KnownDifference d = c.differences().get(mode);
        d.tpDoes().check(run);
        assertThrows(AssertionError.class, () -> c.expected().check(run),
                "TP now meets the peer's expectation: drop the known difference (" + reason + ")");
    }
}
