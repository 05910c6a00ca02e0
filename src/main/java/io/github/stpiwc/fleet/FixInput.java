package io.github.stpiwc.fleet;

/**
 * What one line of input became: a fix, or the reason it is not one.
 *
 * @param fix   the fix; {@code null} when the line was bad
 * @param error {@code source:line: problem} for a bad line; {@code null} for a fix
 */
public record FixInput(FleetFix fix, String error) {

    public static FixInput of(FleetFix fix) {
        return new FixInput(fix, null);
    }

    public static FixInput bad(String error) {
        return new FixInput(null, error);
    }

    public boolean isFix() {
        return fix != null;
    }
}
