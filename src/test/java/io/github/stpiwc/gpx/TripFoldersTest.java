package io.github.stpiwc.gpx;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** Folder names of trips: bounded, never a file of the run nor a device, never hidden, unique, stable. */
class TripFoldersTest {

    @Test
    void aNameIsKeptWhereItFitsAndCutWithAHashOfTheWholeNameWhereItDoesNot() {
        TripFolders f = new TripFolders();
        assertEquals("trip-7_2015", f.claim("trip-7 2015"));
        String cut = f.claim("a".repeat(300));
        assertEquals(TripFolders.MAX_CHARS, cut.length());
        assertTrue(cut.matches("a{69}-[0-9a-f]{10}"), cut);
        assertEquals(cut, new TripFolders().claim("a".repeat(300)), "the same name, the same folder");
        assertNotEquals(cut, new TripFolders().claim("a".repeat(299) + "b"), "names that differ past the cut");
        String wide = new TripFolders().claim("é".repeat(300));
        assertTrue(wide.getBytes(StandardCharsets.UTF_8).length <= TripFolders.MAX_CHARS, wide);
    }

    @Test
    void neverTheRunsOwnFilesADeviceOrAHiddenName() {
        TripFolders f = new TripFolders();
        for (String name : List.of("matches.csv", "route.csv", "route.geojson", "latest", "latest.txt", "TP_route.gpx",
                "S0_snapped.gpx", "Matches.CSV", "nul", "CON.csv", "com1", ".hidden", "..", "", "ends.")) {
            String folder = f.claim(name);
            String lower = folder.toLowerCase(Locale.ROOT);
            assertFalse(Set.of("matches.csv", "route.csv", "route.geojson", "latest", "latest.txt", "nul", "con.csv",
                    "com1", "..").contains(lower), name + " -> " + folder);
            assertFalse(folder.startsWith(".") || folder.endsWith(".") || folder.isEmpty(), name + " -> " + folder);
            assertFalse(lower.endsWith("_route.gpx") && !lower.startsWith("trip_"), name + " -> " + folder);
        }
    }

    @Test
    void namesAreUniqueLetterCaseAsideEvenWhenCut() {
        TripFolders f = new TripFolders();
        Set<String> seen = new HashSet<>();
        for (String name : List.of("Trip", "trip", "TRIP", "a/b", "a?b", "x".repeat(400), "x".repeat(400))) {
            String folder = f.claim(name);
            assertTrue(folder.length() <= TripFolders.MAX_CHARS, folder);
            assertTrue(seen.add(folder.toLowerCase(Locale.ROOT)), name + " -> " + folder + " taken: " + seen);
        }
    }
}
