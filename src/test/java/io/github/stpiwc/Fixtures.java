package io.github.stpiwc;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.URISyntaxException;
import java.net.URL;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/** The bad-input fixtures under {@code src/test/resources/bad-input/}, one file per way of breaking. */
public final class Fixtures {

    /** The sample map of the repository: a real OSM extract around trip 00000051. */
    public static final Path SAMPLE_OSM = Path.of("data", "kubicka", "00000051", "map.osm");
    /** The real trip on that map, in plain CSV. */
    public static final Path SAMPLE_TRIP = Path.of("data", "kubicka", "00000051", "track.csv");

    private Fixtures() {
    }

    /** A trip fixture, e.g. {@code trip("header_only.csv")}. */
    public static Path trip(String name) {
        return resource("bad-input/" + name);
    }

    /** A map fixture, e.g. {@code osm("xxe.osm")}. */
    public static Path osm(String name) {
        return resource("bad-input/osm/" + name);
    }

    private static Path resource(String name) {
        URL url = Fixtures.class.getClassLoader().getResource(name);
        if (url == null) {
            throw new IllegalArgumentException("no test fixture " + name);
        }
        try {
            return Path.of(url.toURI());
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    /**
     * Copies a fixture into {@code dir}, with every {@code @PROBE@} replaced by {@code probeUri}: how
     * the XXE fixtures are pointed at a file whose reading a test can detect.
     */
    public static Path withProbe(Path fixture, Path dir, String probeUri) {
        try {
            String text = Files.readString(fixture, StandardCharsets.UTF_8).replace("@PROBE@", probeUri);
            Path copy = dir.resolve(fixture.getFileName());
            Files.writeString(copy, text, StandardCharsets.UTF_8);
            return copy;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
