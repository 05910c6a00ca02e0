package io.github.stpiwc.cli;

import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.iwc.IwcParameters;
import io.github.stpiwc.stp.StpParameters;
import io.github.stpiwc.tp.TpParameters;
import java.util.List;
import java.util.Locale;
import java.util.function.Function;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import picocli.CommandLine.IDefaultValueProvider;
import picocli.CommandLine.Model.ArgSpec;
import picocli.CommandLine.Model.OptionSpec;

/**
 * The defaults of the matching options, read from the parameter records' {@code defaults()} so that
 * each is written once; and the flag of each record component, so that a record's complaint about a
 * parameter is told to the user in flags.
 */
final class Defaults implements IDefaultValueProvider {

    /** A flag and the record component it sets. */
    private record Flag(String name, String component, Function<MatchOptions, Object> value) {
    }

    private static final List<Flag> FLAGS = List.of(
            new Flag("--min-distance", "minDistanceM", o -> o.stp().minDistanceM()),
            new Flag("--min-axis", "minAxisM", o -> o.stp().minAxisM()),
            new Flag("--max-axis", "maxAxisM", o -> o.stp().maxAxisM()),
            new Flag("--grow-if-empty", "growIfEmpty", o -> o.stp().growIfEmpty()),
            new Flag("--window", "rule", o -> o.stp().rule()),
            new Flag("--window-index", "index", o -> o.stp().index()),
            new Flag("--wd", "constantWd", o -> o.iwc().constantWd()),
            new Flag("--eps-distance", "epsDistanceM", o -> o.iwc().epsDistanceM()),
            new Flag("--eps-angle", "epsAngleRad", o -> o.iwc().epsAngleRad()),
            new Flag("--tp-lag", "lag", o -> o.tp().offline() ? "full" : o.tp().lag()),
            new Flag("--tp-radius", "radiusM", o -> o.tp().radiusM()),
            new Flag("--tp-sigma", "sigmaM", o -> o.tp().sigmaM()),
            new Flag("--tp-heading", "headingWeight", o -> o.tp().headingWeight()),
            new Flag("--tp-beta", "betaM", o -> o.tp().betaM()),
            new Flag("--tp-uturn", "uTurnPenaltyM", o -> o.tp().uTurnPenaltyM()),
            new Flag("--tp-max-gap", "maxGapS", o -> o.tp().maxGapS()),
            new Flag("--tp-min-move", "minMoveM", o -> o.tp().minMoveM()));

    private static final MatchOptions DEFAULTS = new MatchOptions(StpParameters.defaults(), IwcParameters.defaults(),
            TpParameters.defaults());

    @Override
    public String defaultValue(ArgSpec arg) {
        if (arg instanceof OptionSpec o) {
            for (Flag f : FLAGS) {
                if (f.name.equals(o.longestName())) {
                    return text(f.value.apply(DEFAULTS));
                }
            }
        }
        return null;
    }

    /** A default as the command line writes it: 5 rather than 5.0, enums in lower case. */
    private static String text(Object v) {
        if (v instanceof Double d && d == Math.rint(d) && Math.abs(d) < 1e15) {
            return Long.toString(d.longValue());
        }
        if (v instanceof Enum<?> e) {
            return e.name().toLowerCase(Locale.ROOT);
        }
        return String.valueOf(v);
    }

    private static final Pattern WORD = Pattern.compile("\\b[a-z][A-Za-z]*\\b");

    /** A record's message with the names of its components replaced by their flags. */
    static String inFlags(String message) {
        Matcher m = WORD.matcher(message);
        StringBuilder sb = new StringBuilder();
        while (m.find()) {
            String replacement = m.group();
            for (Flag f : FLAGS) {
                if (f.component.equals(m.group())) {
                    replacement = f.name;
                    break;
                }
            }
            m.appendReplacement(sb, Matcher.quoteReplacement(replacement));
        }
        m.appendTail(sb);
        return sb.toString();
    }
}
