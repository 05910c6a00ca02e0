package io.github.stpiwc.api;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.io.StringWriter;
import java.lang.reflect.Method;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.tools.JavaCompiler;
import javax.tools.ToolProvider;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The README's library example, exactly as written there, compiles and matches the sample trip. */
class ReadmeLibraryExampleTest {

    private static final Pattern EXAMPLE = Pattern.compile("<!-- library-example -->\\s*```java\\n(.*?)```",
            Pattern.DOTALL);

    @Test
    void theReadmeExampleCompilesAndPrintsEveryMatchOfTheSampleTrip(@TempDir Path dir) throws Exception {
        Matcher m = EXAMPLE.matcher(Files.readString(Path.of("README.md")));
        assertTrue(m.find(), "README.md has the library example after <!-- library-example -->");
        Path source = dir.resolve("LibraryExample.java");
        Files.writeString(source, m.group(1));
        JavaCompiler javac = ToolProvider.getSystemJavaCompiler();
        StringWriter diagnostics = new StringWriter();
        int compiled = javac.getTask(diagnostics, null, null,
                List.of("-classpath", System.getProperty("java.class.path"), "-d", dir.toString()), null,
                javac.getStandardFileManager(null, null, StandardCharsets.UTF_8).getJavaFileObjects(source)).call()
                ? 0 : 1;
        assertEquals(0, compiled, diagnostics.toString());

        ByteArrayOutputStream printed = new ByteArrayOutputStream();
        PrintStream stdout = System.out;
        try (URLClassLoader loader = new URLClassLoader(new URL[] {dir.toUri().toURL()}, getClass().getClassLoader())) {
            Method main = loader.loadClass("LibraryExample").getMethod("main", String[].class);
            System.setOut(new PrintStream(printed, true, StandardCharsets.UTF_8));
            main.invoke(null, (Object) new String[0]);
        } finally {
            System.setOut(stdout);
        }
        List<String> lines = printed.toString(StandardCharsets.UTF_8).lines().toList();
        assertEquals("3699 road segments", lines.get(0));
        assertEquals(1 + 984, lines.size(), "one line per fix of the sample trip: TP matches every fix");
        for (int i = 1; i < lines.size(); i++) {
            assertTrue(lines.get(i).matches((i - 1) + " 2015-01-01T\\S+Z (way \\d+ from node \\d+ to \\d+|NO_CANDIDATE)"),
                    lines.get(i));
        }
    }
}
