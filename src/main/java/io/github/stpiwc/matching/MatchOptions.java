package io.github.stpiwc.matching;

import io.github.stpiwc.iwc.IwcParameters;
import io.github.stpiwc.stp.StpParameters;

/**
 * Everything that shapes a match.
 *
 * @param stp the STP window and candidate stage
 * @param iwc the IWC scoring stage
 */
public record MatchOptions(StpParameters stp, IwcParameters iwc) {

    public static MatchOptions defaults() {
        return new MatchOptions(StpParameters.defaults(), IwcParameters.defaults());
    }
}
