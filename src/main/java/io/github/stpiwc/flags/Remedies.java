package io.github.stpiwc.flags;

import io.github.stpiwc.InputException;

/** What a reader's remedy is called on a command line: the flag that reads the input anyway. */
public final class Remedies {

    private Remedies() {
    }

    /** The words a command line adds to a refused input's line for its remedy; empty for none. */
    public static String inFlags(InputException.Remedy remedy) {
        return switch (remedy) {
            case NONE -> "";
            case SKIP_BAD_ROWS -> " (or use --skip-bad-rows)";
            case PROFILE_ALL -> " (try --profile all)";
            case NAME_COLUMNS -> " (or name it with --lat-column, --lon-column)";
            case MAP_BYTES -> " (or raise it with --max-map-bytes)";
            case MAP_NODES -> " (or raise it with --max-map-nodes)";
            case MAP_WAYS -> " (or raise it with --max-map-ways)";
            case MAP_RELATIONS -> " (or raise it with --max-map-relations)";
            case MAP_STRINGS -> " (or raise it with --max-map-strings)";
            case MAP_INFLATION -> " (or raise it with --max-map-inflation)";
            case MAP_STRING_BYTES -> " (or raise it with --max-map-string-bytes)";
        };
    }
}
