package io.github.stpiwc.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Debian's {@code chromium} run headless as a child process: loads a page, lets its scripts run
 * (the report draws while it loads), and returns the DOM it ends with or a screenshot, with the console
 * messages the page logged (Chromium writes them to stderr as {@code INFO:CONSOLE} lines).
 */
final class HeadlessChromium {

    /** The command, {@code chromium} unless {@code -Dchromium=PATH} says otherwise. */
    static final String COMMAND = System.getProperty("chromium", "chromium");

    private static final Pattern CONSOLE = Pattern.compile("^\\[[^\\]]*:CONSOLE[^\\]]*\\] (.*)$", Pattern.MULTILINE);
    private static final long TIMEOUT_S = 120;

    private final Path work;
    private final int width;
    private final int height;

    /** What one run of the browser gave. */
    record Run(String dom, List<String> console, String stderr) {
    }

    /**
     * @param work a folder for the browser's profile and output
     * @param width window width [px]
     * @param height window height [px]
     */
    HeadlessChromium(Path work, int width, int height) {
        this.work = work;
        this.width = width;
        this.height = height;
    }

    /** Loads {@code page} (with {@code fragment}, e.g. {@code #zoom=2}, or "") and returns the final DOM. */
    Run dumpDom(Path page, String fragment) throws IOException, InterruptedException {
        return run(page, fragment, "--dump-dom");
    }

    /** Loads {@code page} and saves a PNG screenshot of the window to {@code png}. */
    Run screenshot(Path page, String fragment, Path png) throws IOException, InterruptedException {
        Files.deleteIfExists(png);
        Run r = run(page, fragment, "--screenshot=" + png.toAbsolutePath());
        assertTrue(Files.size(png) > 0, "no screenshot written: " + r.stderr);
        return r;
    }

    private Run run(Path page, String fragment, String mode) throws IOException, InterruptedException {
        Path profile = Files.createTempDirectory(work, "chromium-profile");
        Path stdout = work.resolve("chromium.out");
        Path stderr = work.resolve("chromium.err");
        List<String> cmd = new ArrayList<>(List.of(COMMAND, "--headless", "--no-sandbox", "--disable-gpu",
                "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run",
                "--hide-scrollbars", "--user-data-dir=" + profile.toAbsolutePath(), "--enable-logging=stderr", "--v=0",
                "--window-size=" + width + "," + height, mode,
                page.toAbsolutePath().toUri() + fragment));
        Process p;
        try {
            p = new ProcessBuilder(cmd).redirectOutput(stdout.toFile()).redirectError(stderr.toFile()).start();
        } catch (IOException e) {
            throw new AssertionError("cannot start '" + COMMAND + "' (install it: apt-get install -y chromium, "
                    + "or give its path with -Dchromium=PATH): " + e.getMessage(), e);
        }
        if (!p.waitFor(TIMEOUT_S, TimeUnit.SECONDS)) {
            p.destroyForcibly();
            throw new AssertionError("chromium did not finish within " + TIMEOUT_S + " s");
        }
        String err = Files.readString(stderr, StandardCharsets.UTF_8);
        assertEquals(0, p.exitValue(), "chromium failed: " + err);
        List<String> console = new ArrayList<>();
        Matcher m = CONSOLE.matcher(err);
        while (m.find()) {
            console.add(m.group(1));
        }
        return new Run(Files.readString(stdout, StandardCharsets.UTF_8), console, err);
    }
}
