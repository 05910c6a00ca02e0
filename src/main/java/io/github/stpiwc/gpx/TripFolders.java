package io.github.stpiwc.gpx;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HashSet;
import java.util.HexFormat;
import java.util.Locale;
import java.util.Set;

/**
 * The folder names of a run's trips, made from their names so that they fit any file system: the
 * characters {@code A-Z a-z 0-9 . _ -} kept and every other one made {@code _}; at most
 * {@value #MAX_CHARS} characters (a longer name is cut and ends with a hash of the whole name, so
 * that trips whose names differ only past the cut keep folders of their own, the same from run to
 * run); never a name of the run's own files ({@code matches.csv}, {@code route.csv}, {@code latest},
 * ...) nor one a file system keeps for itself ({@code nul}, {@code con}, a name ending in a dot);
 * never hidden; and unique in the run, letter case aside (as a case-insensitive file system sees
 * names), by a {@code _2}, {@code _3} ... suffix. Claimed before matching: a run never matches its
 * trips to find at the end that it cannot write them.
 */
public final class TripFolders {

    /** The longest folder name [characters, each one byte]: within every file system's 255, eCryptfs's 143 included. */
    public static final int MAX_CHARS = 80;

    /** Hexadecimal digits of the hash that ends a cut name. */
    private static final int HASH_CHARS = 10;

    /** The names of the files a run writes (in its folder or beside it), letter case aside. */
    private static final Set<String> RUN_FILES = Set.of("matches.csv", "route.csv", "route.geojson", "latest",
            "latest.txt");

    /** Names Windows keeps for devices, with or without an extension. */
    private static final Set<String> DEVICES = Set.of("con", "prn", "aux", "nul", "com1", "com2", "com3", "com4",
            "com5", "com6", "com7", "com8", "com9", "lpt1", "lpt2", "lpt3", "lpt4", "lpt5", "lpt6", "lpt7", "lpt8",
            "lpt9");

    private final Set<String> taken = new HashSet<>();

    /** The folder name of the next trip, claimed for it. */
    public String claim(String tripName) {
        String base = String.valueOf(tripName).replaceAll("[^A-Za-z0-9._-]", "_");
        if (base.isEmpty() || base.startsWith(".") || reserved(base)) {
            base = "trip_" + base;
        }
        if (base.endsWith(".")) {
            base = base + "_";
        }
        if (base.length() > MAX_CHARS) {
            base = cut(base, MAX_CHARS - HASH_CHARS - 1) + "-" + hash(tripName);
        }
        String name = base;
        for (int k = 2; !taken.add(name.toLowerCase(Locale.ROOT)); k++) {
            String suffix = "_" + k;
            name = cut(base, MAX_CHARS - suffix.length()) + suffix;
        }
        return name;
    }

    /** Whether a name is one of the run's own files or a device's. */
    private static boolean reserved(String name) {
        String lower = name.toLowerCase(Locale.ROOT);
        int dot = lower.indexOf('.');
        return RUN_FILES.contains(lower) || DEVICES.contains(dot < 0 ? lower : lower.substring(0, dot))
                || lower.endsWith("_route.gpx") || lower.endsWith("_snapped.gpx");
    }

    private static String cut(String name, int chars) {
        String c = name.length() <= chars ? name : name.substring(0, chars);
        return c.endsWith(".") ? c.substring(0, c.length() - 1) + "_" : c;
    }

    private static String hash(String tripName) {
        try {
            byte[] d = MessageDigest.getInstance("SHA-256").digest(String.valueOf(tripName)
                    .getBytes(StandardCharsets.UTF_8));
            return HexFormat.of().formatHex(d).substring(0, HASH_CHARS);
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every Java has SHA-256", e);
        }
    }
}
