package io.github.stpiwc.report;

import static io.github.stpiwc.Pixels.blend;
import static io.github.stpiwc.Pixels.count;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * The report in a real browser: headless Chromium loads it with no console message, draws the
 * network, the points and every layer, and shows a point's details. Run with
 * {@code mvn -o -Pbrowser test}; the screenshots land in {@code target/browser/}.
 */
@Tag("browser")
class ReportInBrowserTest {

    private static final Path OUT = Path.of("target", "browser");
    private static final Path PAGE_51 = OUT.resolve("report-00000051.html");
    /** The larger recorded trip of the thesis's data, when the shared data set is present. */
    private static final Path TRACK_13 = Path.of("..", "shared", "data", "kubicka", "00000013");

    private static final Pattern STATUS = Pattern.compile("<p id=\"status\"([^>]*)>");
    private static final Pattern ATTRIBUTE = Pattern.compile("data-([a-z-]+)=\"([^\"]*)\"");

    /** The page background, the GPS point dots and the score-2 markers (see report.css and report.js). */
    private static final int BACKGROUND = 0xfbfbf8;
    private static final int POINT = 0x111111;
    private static final int SCORE_2 = 0x1e9e3a;
    private static final int[] ROAD_LEVELS = {0x5f6670, 0x7d848d, 0xa3a8af, 0xc3c7cc};

    private static HeadlessChromium chromium;

    @BeforeAll
    static void writeReport() throws IOException {
        Files.createDirectories(OUT);
        chromium = new HeadlessChromium(OUT, 1400, 1600);
        new HtmlReport().write(PAGE_51, RecordedTrip.track51().withTruth());
    }

    @Test
    void loadsWithoutConsoleMessagesAndDrawsEveryLayer() throws Exception {
        HeadlessChromium.Run r = chromium.dumpDom(PAGE_51, "");
        assertEquals(List.of(), r.console());
        Map<String, String> status = status(r.dom());
        assertEquals("drawn", status.get("state"), r.dom());
        assertFalse(status.containsKey("errors"));
        assertEquals("network,truth,points,variant:S0,variant:GV,variant:AV,variant:iwc,variant:TP,route:TP",
                status.get("layers"), "every variant's layer, then the route of the one with a path");
        assertTrue(Integer.parseInt(status.get("segments")) > 1000, status.toString());
        assertTrue(Integer.parseInt(status.get("points")) > 100, status.toString());
        // every matched point of the four thesis variants (points 2 .. n-1) and of TP (every point)
        assertEquals(4 * 982 + 984, Integer.parseInt(status.get("markers")), "every matched point of every variant");
    }

    @Test
    void pointFromTheAddressShowsItsDetails() throws Exception {
        HeadlessChromium.Run r = chromium.dumpDom(PAGE_51, "#point=312&zoom=1.2");
        assertEquals(List.of(), r.console());
        Matcher m = Pattern.compile("<div id=\"tooltip\"([^>]*)>(.*?)</div>", Pattern.DOTALL).matcher(r.dom());
        assertTrue(m.find(), r.dom());
        assertFalse(m.group(1).contains("hidden"), "the tooltip is shown");
        String tip = m.group(2);
        assertTrue(tip.contains("<b>Point 312</b>"), tip);
        for (String column : new String[] {"candidates", "d [m]", "a [rad]", "b [rad]", "w_d", "weight", "score"}) {
            assertTrue(tip.contains("<th>" + column + "</th>"), column);
        }
        for (String v : new String[] {"S0", "GV", "AV", "iwc", "TP"}) {
            assertTrue(tip.contains("<th>" + v + "</th><td>matched</td>"), v);
        }
    }

    @Test
    void screenshotShowsNetworkPointsTruthAndScores() throws Exception {
        Path png = OUT.resolve("report-00000051.png");
        HeadlessChromium.Run r = chromium.screenshot(PAGE_51, "#point=312&zoom=1.2", png);
        assertEquals(List.of(), r.console());
        BufferedImage img = ImageIO.read(png.toFile());
        assertEquals(1400, img.getWidth());
        int roads = 0;
        for (int level : ROAD_LEVELS) {
            roads += count(img, level, 12);
        }
        assertTrue(roads > 300, "road pixels: " + roads);
        assertTrue(count(img, POINT, 12) > 200, "GPS point pixels");
        assertTrue(count(img, SCORE_2, 12) > 200, "score-2 marker pixels");
        assertTrue(count(img, blend(0xf2b705, BACKGROUND, 0.6), 16) > 200, "true route pixels");
    }

    @Test
    void eachVariantLayerCanBeShownAlone() throws Exception {
        Map<String, Integer> colours = Map.of("S0", 0x1f5fd6, "GV", 0x8e44ad, "AV", 0x0fa3b1, "iwc", 0xe0489b,
                "TP", 0x1b7a3a);
        for (Map.Entry<String, Integer> e : colours.entrySet()) {
            Path png = OUT.resolve("report-00000051-" + e.getKey() + ".png");
            HeadlessChromium.Run r = chromium.screenshot(PAGE_51,
                    "#point=312&zoom=1.2&layers=variant:" + e.getKey(), png);
            assertEquals(List.of(), r.console());
            BufferedImage img = ImageIO.read(png.toFile());
            assertTrue(count(img, blend(e.getValue(), BACKGROUND, 0.85), 16) > 200, e.getKey() + " segment pixels");
            for (Map.Entry<String, Integer> other : colours.entrySet()) {
                if (!other.getKey().equals(e.getKey())) {
                    assertEquals(0, count(img, blend(other.getValue(), BACKGROUND, 0.85), 8),
                            other.getKey() + " is hidden");
                }
            }
            assertEquals(0, count(img, ROAD_LEVELS[2], 4), "the network is hidden");
        }
    }

    @Test
    void routeLayerAloneDrawsTheRouteOfTp() throws Exception {
        Path png = OUT.resolve("report-00000051-route-TP.png");
        HeadlessChromium.Run r = chromium.screenshot(PAGE_51, "#point=312&zoom=1.2&layers=route:TP", png);
        assertEquals(List.of(), r.console());
        BufferedImage img = ImageIO.read(png.toFile());
        // the route is a band of TP's colour at 45 % over the background (report.js, drawRoute)
        assertTrue(count(img, blend(0x1b7a3a, BACKGROUND, 0.45), 16) > 500, "route band pixels");
        assertEquals(0, count(img, blend(0x1b7a3a, BACKGROUND, 0.85), 8), "TP's chosen segments are hidden");
        assertEquals(0, count(img, ROAD_LEVELS[2], 4), "the network is hidden");
    }

    @Test
    void aScriptErrorWouldBeCaught() throws Exception {
        Path bad = OUT.resolve("broken.html");
        Files.writeString(bad, "<!DOCTYPE html><html><body><script>undefinedFunction();</script></body></html>");
        HeadlessChromium.Run r = chromium.dumpDom(bad, "");
        assertEquals(1, r.console().size(), r.stderr());
        assertTrue(r.console().get(0).contains("Uncaught ReferenceError"), r.console().get(0));
    }

    @Test
    void largeRecordedTripStaysDrawable() throws Exception {
        Assumptions.assumeTrue(Files.isDirectory(TRACK_13), "the shared data set is not here: " + TRACK_13);
        RecordedTrip t = RecordedTrip.load(TRACK_13);
        Path page = OUT.resolve("report-00000013.html");
        long start = System.nanoTime();
        new HtmlReport().write(page, t.withTruth());
        double writeMs = (System.nanoTime() - start) / 1e6;
        HeadlessChromium.Run r = chromium.dumpDom(page, "");
        assertEquals(List.of(), r.console());
        Map<String, String> status = status(r.dom());
        assertEquals("drawn", status.get("state"));
        int segments = Integer.parseInt(status.get("segments"));
        assertTrue(segments > 1000 && segments < t.network.edges().size(), "thinned network: " + segments);
        System.out.printf("00000013: %d points, %d segments in the map; report %.1f MB written in %.0f ms; "
                        + "first frame: %d road segments (%s thinned) in %s ms%n", t.trip.size(),
                t.network.edges().size(), Files.size(page) / 1e6, writeMs, segments, status.get("thinned"),
                status.get("draw-ms"));
        chromium.screenshot(page, "", OUT.resolve("report-00000013.png"));
    }

    private static Map<String, String> status(String dom) {
        Matcher m = STATUS.matcher(dom);
        assertTrue(m.find(), "no status element");
        Map<String, String> out = new HashMap<>();
        Matcher a = ATTRIBUTE.matcher(m.group(1));
        while (a.find()) {
            out.put(a.group(1), a.group(2));
        }
        return out;
    }
}
