package io.github.stpiwc;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import org.junit.jupiter.api.Test;

/** The code's licence: Apache-2.0, its text at the top level as published, named in the pom; the data keep theirs. */
class LicenceTest {

    /** SHA-256 of https://www.apache.org/licenses/LICENSE-2.0.txt, byte for byte. */
    private static final String APACHE_2_0_SHA256 = "cfc7749b96f63bd31c3c42b5c471bf756814053e847c10f3eb003417bc523d30";

    @Test
    void theLicenceFileIsTheApacheLicence20Verbatim() throws IOException, NoSuchAlgorithmException {
        byte[] text = Files.readAllBytes(Path.of("LICENSE"));
        assertEquals(APACHE_2_0_SHA256, HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(text)));
    }

    @Test
    void thePomNamesItAndTheDataKeepTheirOwnLicences() throws IOException {
        String pom = Files.readString(Path.of("pom.xml"));
        assertTrue(pom.matches("(?s).*<licenses>\\s*<license>\\s*<name>Apache-2.0</name>.*</licenses>.*"), "pom");
        String data = Files.readString(Path.of("data", "README.md"));
        assertTrue(data.contains("Open Database License (ODbL)"), "the map data's own licence is kept");
    }
}
