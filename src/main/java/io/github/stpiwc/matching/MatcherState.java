package io.github.stpiwc.matching;

import java.io.Serializable;

/**
 * The online state of one trip in one matcher ({@link Matcher#snapshot()}): immutable and
 * serializable, with segments and nodes held by their dense indices in the road network.
 */
public interface MatcherState extends Serializable {

    /** The strategy whose matcher took it. */
    Strategy strategy();
}
