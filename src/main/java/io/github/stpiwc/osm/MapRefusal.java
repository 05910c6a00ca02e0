package io.github.stpiwc.osm;

import io.github.stpiwc.InputException;
import java.io.IOException;
import java.nio.file.Path;

/**
 * A map refused while a stream under the XML parser is read (a budget passed, gzip data that is
 * not what it should be): an {@link IOException}, which the parser passes on as it is, that
 * {@link OsmReader} turns into the one-line {@link InputException} naming the file. The problem
 * names the byte where it is, not the line: the parser reads ahead of the line it reports.
 */
final class MapRefusal extends IOException {

    private final String problem;
    private final InputException.Remedy remedy;

    /**
     * @param problem what is wrong, and where
     * @param remedy  what the user may change so that the map is read anyway
     */
    MapRefusal(String problem, InputException.Remedy remedy) {
        super(problem);
        this.problem = problem;
        this.remedy = remedy;
    }

    /** The refusal of a file. */
    InputException refusal(Path file) {
        return new InputException(file, 0, 0, problem, remedy);
    }
}
