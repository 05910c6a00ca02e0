package io.github.stpiwc.server.page;

import static io.github.stpiwc.Pixels.blend;
import static io.github.stpiwc.Pixels.count;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.MatchServer;
import io.github.stpiwc.server.ServeOptions;
import io.github.stpiwc.server.ServerContext;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * The match page in a real browser against a real server: {@link MatchServer} on a free loopback
 * port serves the page's endpoints on the Andorra map; headless Chromium loads the page, a trip file
 * is dragged onto it from the disk (or chosen in its file input, or its coordinates typed and the
 * button pressed from the keyboard), and the page draws the roads, the fixes, the route and the
 * snapped points, with no console message. Run with {@code mvn -o -Pbrowser test}; the screenshots
 * land in {@code target/browser/}.
 */
@Tag("browser")
class MatchPageInBrowserTest {

    private static final Path OUT = Path.of("target", "browser");
    /** The colours of page.css: the route band (45 % over the background), snapped points, major roads. */
    private static final int BACKGROUND = 0xfbfbf8;
    private static final int ROUTE = 0x1b7a3a;
    private static final int SNAP = 0x1f5fd6;
    private static final int ERROR_INK = 0x8a0018;

    private static MatchServer server;
    private static JsonNode mapInfo;
    private DevToolsChromium chromium;

    @BeforeAll
    static void startServer() throws IOException, InterruptedException {
        ServerContext ctx = Andorra.context(ServeOptions.defaults().withAddress("127.0.0.1", 0).withWorkers(1, 8)
                .withAccessLog(false));
        server = MatchServer.start(ctx, MatchPage.endpoints(ctx));
        mapInfo = HttpAnswer.JSON.readTree(HttpClient.newHttpClient().send(HttpRequest.newBuilder(
                server.uri().resolve("/v1/map")).build(), HttpResponse.BodyHandlers.ofString()).body());
    }

    @AfterAll
    static void stopServer() {
        server.close();
    }

    @BeforeEach
    void openPage() throws Exception {
        chromium = DevToolsChromium.start(OUT, 1400, 1000);
        chromium.navigate(server.uri());
        chromium.waitFor("document.getElementById('status').dataset.state === 'ready'");
    }

    @AfterEach
    void closeBrowser() throws IOException, InterruptedException {
        chromium.close();
    }

    @Test
    void aDroppedTripIsDrawnOverTheRoads() throws Exception {
        chromium.dropFile("#drop", Andorra.TRIP);
        JsonNode s = drawn();
        assertEquals("TP", s.get("variant").asText());
        assertEquals(21, s.get("points").asInt());
        assertEquals(21, s.get("matched").asInt());
        assertEquals(s.get("matched").asInt(), s.get("markers").asInt(), "a marker per matched point");
        assertEquals(21, chromium.eval("document.querySelectorAll('#layer-snaps path.snap').length").asInt());
        assertEquals(21, chromium.eval("document.querySelectorAll('#layer-fixes path.fix').length").asInt());
        int routePoints = s.get("routePoints").asInt();
        assertTrue(routePoints > 1, s.toString());
        assertEquals(routePoints, chromium.eval("[...document.querySelectorAll('#layer-route path')]"
                + ".reduce((n, p) => n + p.getAttribute('d').split(/[ML]/).filter(Boolean).length, 0)").asInt(),
                "the route path has a vertex per route point");
        assertWithinMap(s.get("routeBbox").asText());
        assertTrue(s.get("roads").asInt() > 20, "the roads around the trip: " + s);
        assertTrue(chromium.eval("document.querySelector('#layer-roads path').getAttribute('d').length").asInt() > 100);
        assertEquals("andorra_trip.csv", chromium.eval("document.querySelector('#summary') && "
                + "document.getElementById('status').textContent.match(/andorra_trip\\.csv/)[0]").asText());
        assertEquals(List.of(), chromium.messages());

        Path png = OUT.resolve("match-page-andorra.png");
        chromium.screenshot(png);
        BufferedImage img = ImageIO.read(png.toFile());
        assertTrue(count(img, blend(ROUTE, BACKGROUND, 0.45), 14) > 500, "route band pixels");
        assertTrue(count(img, SNAP, 12) > 100, "snapped point pixels");
        assertTrue(count(img, 0xa3a8af, 6) + count(img, 0x7d848d, 6) + count(img, 0x5f6670, 6) > 300, "road pixels");
    }

    @Test
    void theMapStartsWithTheRoadsOfItsCentre() throws Exception {
        chromium.waitFor("document.getElementById('roads-note').textContent !== ''");
        String note = chromium.eval("document.getElementById('roads-note').textContent").asText();
        assertTrue(note.matches("[0-9,]+ road segments drawn\\."), "Andorra's 21,245 segments are over the bound: "
                + "the page starts on a part of the map that holds fewer: " + note);
        assertTrue(chromium.eval("document.querySelectorAll('#layer-roads path').length").asInt() > 0);
        assertEquals(mapInfo.get("segments").asText(), chromium.eval("document.getElementById('status').dataset.segments")
                .asText());
        assertEquals(List.of(), chromium.messages());
        chromium.screenshot(OUT.resolve("match-page-start.png"));
    }

    @Test
    void clickingASnappedPointShowsItsMatch() throws Exception {
        chromium.dropFile("#drop", Andorra.TRIP);
        drawn();
        JsonNode at = chromium.eval("(() => { const r = document.querySelector('#layer-snaps path[data-point=\"10\"]')"
                + ".getBoundingClientRect(); return [r.left + r.width / 2, r.top + r.height / 2]; })()");
        for (String type : new String[] {"mousePressed", "mouseReleased"}) {
            chromium.send("Input.dispatchMouseEvent", DevToolsChromium.params().put("type", type)
                    .put("x", at.get(0).asDouble()).put("y", at.get(1).asDouble()).put("button", "left")
                    .put("clickCount", 1));
        }
        chromium.waitFor("document.querySelector('#details tbody').textContent.includes('matched among')");
        String details = chromium.eval("document.querySelector('#details tbody').innerText").asText();
        assertTrue(details.contains("way\t") && details.contains("distance\t"), details);
        assertTrue(chromium.eval("document.getElementById('point').value").asText().matches("\\d+"));
        assertEquals(List.of(), chromium.messages());
        chromium.send("Emulation.setDeviceMetricsOverride", DevToolsChromium.params().put("width", 1400)
                .put("height", 1500).put("deviceScaleFactor", 1).put("mobile", false));
        chromium.screenshot(OUT.resolve("match-page-details.png"));
    }

    @Test
    void aChosenGpxAndTypedCoordinatesAreMatchedToo() throws Exception {
        Path gpx = OUT.resolve("andorra_trip.gpx");
        StringBuilder text = new StringBuilder();
        StringBuilder xml = new StringBuilder("<?xml version=\"1.0\"?>\n<gpx version=\"1.1\" creator=\"test\" "
                + "xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><trkseg>\n");
        List<String> rows = Files.readAllLines(Andorra.TRIP);
        for (String row : rows.subList(1, rows.size())) {
            String[] f = row.split(",");
            xml.append("<trkpt lat=\"").append(f[1]).append("\" lon=\"").append(f[2]).append("\"><time>")
                    .append(Instant.ofEpochSecond(Long.parseLong(f[0]))).append("</time></trkpt>\n");
            text.append(f[2]).append(',').append(f[1]).append('\n');
        }
        Files.writeString(gpx, xml.append("</trkseg></trk></gpx>\n"));
        chromium.chooseFile("#file", gpx);
        JsonNode s = drawn();
        assertEquals(21, s.get("points").asInt());
        assertTrue(s.get("routePoints").asInt() > 1);

        chromium.eval("document.getElementById('coords').focus()");
        chromium.type(text.toString());
        chromium.press("Tab", "Tab", 9);
        assertEquals("match-coords", chromium.eval("document.activeElement.id").asText(), "the button is next");
        chromium.press("Enter", "Enter", 13);
        chromium.waitFor("document.getElementById('status').textContent.includes('pasted')");
        s = drawn();
        assertEquals(21, s.get("matched").asInt());
        assertWithinMap(s.get("routeBbox").asText());
        assertEquals(List.of(), chromium.messages());
        chromium.screenshot(OUT.resolve("match-page-pasted.png"));
    }

    @Test
    void aBadFileShowsTheServersMessage() throws Exception {
        Path bad = OUT.resolve("bad_trip.csv");
        Files.writeString(bad, "timestamp,latitude,longitude\n1420070400,42.623636,1.532909\n1420070402,north,1.5\n");
        chromium.dropFile("#drop", bad);
        chromium.waitFor("document.getElementById('status').dataset.state === 'error'");
        String shown = chromium.eval("document.getElementById('error').firstChild.textContent").asText();
        assertFalse(chromium.eval("document.getElementById('error').hidden").asBoolean());
        String sent = HttpClient.newHttpClient().send(HttpRequest.newBuilder(
                server.uri().resolve("/v1/trips/match?name=bad_trip.csv")).POST(HttpRequest.BodyPublishers.ofFile(bad))
                .build(), HttpResponse.BodyHandlers.ofString()).body();
        assertEquals(HttpAnswer.JSON.readTree(sent).get("message").asText(), shown);
        assertTrue(shown.startsWith("bad_trip.csv:3: "), shown);
        assertEquals(shown, chromium.eval("document.getElementById('status').dataset.error").asText());
        assertTrue(chromium.eval("document.getElementById('error').textContent").asText()
                .endsWith("Tick \u201cskip unreadable rows\u201d and drop the file again to skip such rows."));
        List<String> messages = chromium.messages();
        assertEquals(1, messages.size(), messages.toString());
        assertTrue(messages.get(0).startsWith("error: Failed to load resource: the server responded with a status "
                + "of 400"), "the browser's own line for the refused request, and nothing of the page's: " + messages);
        Path png = OUT.resolve("match-page-error.png");
        chromium.screenshot(png);
        assertTrue(count(ImageIO.read(png.toFile()), ERROR_INK, 20) > 100, "the message is shown");
    }

    /** Waits for the page to have drawn a match, and gives its status element's data attributes. */
    private JsonNode drawn() throws InterruptedException {
        chromium.waitFor("['drawn', 'error'].includes(document.getElementById('status').dataset.state)");
        JsonNode s = chromium.eval("Object.assign({}, document.getElementById('status').dataset)");
        assertEquals("drawn", s.get("state").asText(), s.toString());
        return s;
    }

    private static void assertWithinMap(String routeBbox) {
        String[] b = routeBbox.split(",");
        JsonNode m = mapInfo.get("bbox");
        assertEquals(4, b.length, routeBbox);
        assertTrue(Double.parseDouble(b[0]) >= m.get(0).asDouble() && Double.parseDouble(b[1]) >= m.get(1).asDouble()
                && Double.parseDouble(b[2]) <= m.get(2).asDouble() && Double.parseDouble(b[3]) <= m.get(3).asDouble(),
                "the route " + routeBbox + " within the map " + m);
    }
}
