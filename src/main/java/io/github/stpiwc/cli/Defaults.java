package io.github.stpiwc.cli;

import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.iwc.IwcParameters;
import io.github.stpiwc.stp.StpParameters;
import io.github.stpiwc.tp.TpParameters;
import io.github.stpiwc.trajectory.TripOptions;
import java.util.List;
import java.util.Locale;
import java.util.function.Supplier;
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
    private record Flag(String name, String component, Supplier<Object> value) {
    }

    private static final MatchOptions DEFAULTS = new MatchOptions(StpParameters.defaults(), IwcParameters.defaults(),
            TpParameters.defaults());

    private static final List<Flag> FLAGS = List.of(
            new Flag("--min-distance", "minDistanceM", () -> DEFAULTS.stp().minDistanceM()),
            new Flag("--min-axis", "minAxisM", () -> DEFAULTS.stp().minAxisM()),
            new Flag("--max-axis", "maxAxisM", () -> DEFAULTS.stp().maxAxisM()),
            new Flag("--grow-if-empty", "growIfEmpty", () -> DEFAULTS.stp().growIfEmpty()),
            new Flag("--window", "rule", () -> DEFAULTS.stp().rule()),
            new Flag("--window-index", "index", () -> DEFAULTS.stp().index()),
            new Flag("--wd", "constantWd", () -> DEFAULTS.iwc().constantWd()),
            new Flag("--eps-distance", "epsDistanceM", () -> DEFAULTS.iwc().epsDistanceM()),
            new Flag("--eps-angle", "epsAngleRad", () -> DEFAULTS.iwc().epsAngleRad()),
            new Flag("--tp-lag", "lag", () -> DEFAULTS.tp().offline() ? "full" : DEFAULTS.tp().lag()),
            new Flag("--tp-radius", "radiusM", () -> DEFAULTS.tp().radiusM()),
            new Flag("--tp-sigma", "sigmaM", () -> DEFAULTS.tp().sigmaM()),
            new Flag("--tp-heading", "headingWeight", () -> DEFAULTS.tp().headingWeight()),
            new Flag("--tp-beta", "betaM", () -> DEFAULTS.tp().betaM()),
            new Flag("--tp-uturn", "uTurnPenaltyM", () -> DEFAULTS.tp().uTurnPenaltyM()),
            new Flag("--tp-max-speed", "maxSpeedMps", () -> DEFAULTS.tp().maxSpeedMps()),
            new Flag("--tp-detour", "detourFactor", () -> DEFAULTS.tp().detourFactor()),
            new Flag("--tp-min-move", "minMoveM", () -> DEFAULTS.tp().minMoveM()),
            new Flag("--speed-unit", "speedUnit", () -> TripOptions.defaults().speedUnit()),
            new Flag("--zone", "zone", () -> TripOptions.defaults().zone()),
            new Flag("--time-unit", "epochUnit", () -> TripOptions.defaults().epochUnit()));

    @Override
    public String defaultValue(ArgSpec arg) {
        if (arg instanceof OptionSpec o) {
            for (Flag f : FLAGS) {
                if (f.name.equals(o.longestName())) {
                    return text(f.value.get());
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
