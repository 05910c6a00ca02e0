package io.github.stpiwc.gpx;

import static org.junit.jupiter.api.Assertions.assertFalse;

import java.io.File;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import javax.xml.XMLConstants;
import javax.xml.transform.stream.StreamSource;
import javax.xml.validation.Schema;
import javax.xml.validation.SchemaFactory;
import javax.xml.validation.Validator;
import org.xml.sax.SAXException;

/** Checks GPX files that a test wrote against the Topografix GPX 1.1 schema. */
public final class Gpx11Schema {

    private static final Pattern E_NOTATION = Pattern.compile("\\d[eE]-?\\d");
    private static Schema schema;

    private Gpx11Schema() {
    }

    private static synchronized Schema schema() throws SAXException {
        if (schema == null) {
            SchemaFactory sf = SchemaFactory.newInstance(XMLConstants.W3C_XML_SCHEMA_NS_URI);
            sf.setProperty(XMLConstants.ACCESS_EXTERNAL_DTD, "");
            sf.setProperty(XMLConstants.ACCESS_EXTERNAL_SCHEMA, "");
            schema = sf.newSchema(new File("src/test/resources/schema/gpx-1.1.xsd"));
        }
        return schema;
    }

    /**
     * Validates every {@code .gpx} file of a folder and its subfolders (a run's folder, or an output
     * folder of runs) and checks it has no number in E notation.
     *
     * @return the files checked
     */
    public static List<Path> assertAllValid(Path folder) {
        try (Stream<Path> s = Files.walk(folder)) {
            List<Path> files = s.filter(p -> p.toString().endsWith(".gpx") && !Files.isSymbolicLink(p.getParent()))
                    .sorted().toList();
            Validator v = schema().newValidator();
            for (Path f : files) {
                v.validate(new StreamSource(f.toFile()));
                assertFalse(E_NOTATION.matcher(Files.readString(f)).find(), "E notation in " + f);
            }
            return files;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (SAXException e) {
            throw new AssertionError("not valid GPX 1.1: " + e.getMessage(), e);
        }
    }
}
