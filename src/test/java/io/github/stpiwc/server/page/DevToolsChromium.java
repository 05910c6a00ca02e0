package io.github.stpiwc.server.page;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.net.http.WebSocket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Base64;
import java.util.Collections;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionStage;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Stream;

/**
 * Debian's {@code chromium}, headless, driven through its DevTools protocol over the JDK's own
 * WebSocket client: navigates, evaluates script, drags a file from the disk onto a point of the page
 * as a user's drag would ({@code Input.dispatchDragEvent}, which the page sees as real
 * {@code dragover} and {@code drop} events with the file in their {@code DataTransfer}), sets the
 * files of a file input ({@code DOM.setFileInputFiles}), types, presses keys, and takes screenshots;
 * and keeps every console message, uncaught exception and browser log entry the page gave.
 */
final class DevToolsChromium implements AutoCloseable {

    /** The command, {@code chromium} unless {@code -Dchromium=PATH} says otherwise. */
    static final String COMMAND = System.getProperty("chromium", "chromium");
    private static final Duration TIMEOUT = Duration.ofSeconds(60);
    private static final ObjectMapper JSON = new ObjectMapper();

    private final Process process;
    private final Path profile;
    private final WebSocket socket;
    private final AtomicInteger ids = new AtomicInteger();
    private final Map<Integer, CompletableFuture<JsonNode>> pending = new ConcurrentHashMap<>();
    private final List<String> messages = Collections.synchronizedList(new ArrayList<>());

    private DevToolsChromium(Process process, Path profile, WebSocket socket) {
        this.process = process;
        this.profile = profile;
        this.socket = socket;
    }

    /**
     * Starts the browser with a window of {@code width} by {@code height} pixels, its profile and log
     * in a new folder of {@code work}, and attaches to its page.
     */
    static DevToolsChromium start(Path work, int width, int height) throws Exception {
        Files.createDirectories(work);
        Path profile = Files.createTempDirectory(work, "chromium-profile");
        List<String> cmd = List.of(COMMAND, "--headless", "--no-sandbox", "--disable-gpu",
                "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run",
                "--hide-scrollbars", "--user-data-dir=" + profile.toAbsolutePath(), "--remote-debugging-port=0",
                "--remote-debugging-address=127.0.0.1", "--window-size=" + width + "," + height, "about:blank");
        Process p;
        try {
            p = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(work.resolve("chromium.log").toFile())
                    .start();
        } catch (IOException e) {
            throw new AssertionError("cannot start '" + COMMAND + "' (install it: apt-get install -y chromium, "
                    + "or give its path with -Dchromium=PATH): " + e.getMessage(), e);
        }
        Path portFile = profile.resolve("DevToolsActivePort");
        long deadline = System.nanoTime() + TIMEOUT.toNanos();
        while (!Files.exists(portFile) || Files.readAllLines(portFile).size() < 2) {
            if (!p.isAlive() || System.nanoTime() > deadline) {
                p.destroyForcibly();
                throw new AssertionError("chromium gave no DevTools port: " + Files.readString(work.resolve("chromium.log")));
            }
            Thread.sleep(50);
        }
        int port = Integer.parseInt(Files.readAllLines(portFile).get(0).trim());
        HttpClient http = HttpClient.newHttpClient();
        String list = http.send(HttpRequest.newBuilder(URI.create("http://127.0.0.1:" + port + "/json/list"))
                .timeout(TIMEOUT).build(), HttpResponse.BodyHandlers.ofString()).body();
        String page = null;
        for (JsonNode t : JSON.readTree(list)) {
            if (t.get("type").asText().equals("page")) {
                page = t.get("webSocketDebuggerUrl").asText();
            }
        }
        if (page == null) {
            p.destroyForcibly();
            throw new AssertionError("chromium has no page: " + list);
        }
        Listener listener = new Listener();
        WebSocket ws = http.newWebSocketBuilder().connectTimeout(TIMEOUT).buildAsync(URI.create(page), listener)
                .get(TIMEOUT.toSeconds(), TimeUnit.SECONDS);
        DevToolsChromium c = new DevToolsChromium(p, profile, ws);
        listener.owner = c;
        c.send("Runtime.enable");
        c.send("Log.enable");
        c.send("Page.enable");
        return c;
    }

    /** Calls a DevTools method with no parameter; its result. */
    JsonNode send(String method) {
        return send(method, JSON.createObjectNode());
    }

    /** Calls a DevTools method; its result, or an AssertionError with the browser's error. */
    JsonNode send(String method, ObjectNode params) {
        int id = ids.incrementAndGet();
        CompletableFuture<JsonNode> answer = new CompletableFuture<>();
        pending.put(id, answer);
        ObjectNode call = JSON.createObjectNode().put("id", id).put("method", method);
        call.set("params", params);
        socket.sendText(call.toString(), true).join();
        JsonNode reply;
        try {
            reply = answer.get(TIMEOUT.toSeconds(), TimeUnit.SECONDS);
        } catch (Exception e) {
            throw new AssertionError(method + " got no answer: " + e, e);
        }
        if (reply.has("error")) {
            throw new AssertionError(method + ": " + reply.get("error"));
        }
        return reply.get("result");
    }

    static ObjectNode params() {
        return JSON.createObjectNode();
    }

    /** Loads {@code uri} and waits for its load event. */
    void navigate(URI uri) throws InterruptedException {
        send("Page.navigate", params().put("url", uri.toString()));
        waitFor("document.readyState === 'complete'");
    }

    /** The value of a script expression (awaited when a promise), as JSON. */
    JsonNode eval(String expression) {
        JsonNode r = send("Runtime.evaluate", params().put("expression", expression).put("returnByValue", true)
                .put("awaitPromise", true));
        if (r.has("exceptionDetails")) {
            throw new AssertionError("the script threw: " + r.get("exceptionDetails"));
        }
        return r.get("result").path("value");
    }

    /** Waits until a script expression is true. */
    void waitFor(String expression) throws InterruptedException {
        long deadline = System.nanoTime() + TIMEOUT.toNanos();
        while (!eval("Boolean(" + expression + ")").asBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("never true in " + TIMEOUT.toSeconds() + " s: " + expression);
            }
            Thread.sleep(50);
        }
    }

    /** Drags {@code file} from the disk over the element of {@code selector} and drops it at its centre. */
    void dropFile(String selector, Path file) {
        JsonNode r = eval("(() => { const r = document.querySelector('" + selector + "').getBoundingClientRect();"
                + " return [r.left + r.width / 2, r.top + r.height / 2]; })()");
        for (String type : new String[] {"dragEnter", "dragOver", "drop"}) {
            ObjectNode p = params().put("type", type).put("x", r.get(0).asDouble()).put("y", r.get(1).asDouble());
            ObjectNode data = p.putObject("data");
            data.putArray("items");
            data.putArray("files").add(file.toAbsolutePath().toString());
            data.put("dragOperationsMask", 1);
            send("Input.dispatchDragEvent", p);
        }
    }

    /** Sets the files of the file input of {@code selector}, as a user choosing them does. */
    void chooseFile(String selector, Path file) {
        int root = send("DOM.getDocument").get("root").get("nodeId").asInt();
        int node = send("DOM.querySelector", params().put("nodeId", root).put("selector", selector)).get("nodeId").asInt();
        ObjectNode p = params().put("nodeId", node);
        p.putArray("files").add(file.toAbsolutePath().toString());
        send("DOM.setFileInputFiles", p);
    }

    /** Types {@code text} into the focused element. */
    void type(String text) {
        send("Input.insertText", params().put("text", text));
    }

    /** Presses and releases a key such as {@code Enter} or {@code Tab} ({@code code} as DOM names it). */
    void press(String key, String code, int keyCode) {
        for (String type : new String[] {"rawKeyDown", "keyUp"}) {
            send("Input.dispatchKeyEvent", params().put("type", type).put("key", key).put("code", code)
                    .put("windowsVirtualKeyCode", keyCode));
        }
        if (key.equals("Enter")) {
            send("Input.dispatchKeyEvent", params().put("type", "char").put("text", "\r"));
        }
    }

    /** Saves a PNG of the page's window. */
    void screenshot(Path png) throws IOException {
        String data = send("Page.captureScreenshot", params().put("format", "png")).get("data").asText();
        Files.createDirectories(png.getParent());
        Files.write(png, Base64.getDecoder().decode(data));
    }

    /** Every console message, uncaught exception and browser log entry so far, as {@code level: text}. */
    List<String> messages() {
        synchronized (messages) {
            return List.copyOf(messages);
        }
    }

    private void event(JsonNode m) {
        JsonNode p = m.path("params");
        switch (m.path("method").asText()) {
            case "Runtime.consoleAPICalled" -> {
                StringBuilder sb = new StringBuilder(p.path("type").asText()).append(':');
                for (JsonNode a : p.path("args")) {
                    sb.append(' ').append(a.has("value") ? a.get("value").asText() : a.path("description").asText());
                }
                messages.add(sb.toString());
            }
            case "Runtime.exceptionThrown" -> messages.add("exception: " + p.path("exceptionDetails")
                    .path("exception").path("description").asText(p.path("exceptionDetails").path("text").asText()));
            case "Log.entryAdded" -> messages.add(p.path("entry").path("level").asText() + ": "
                    + p.path("entry").path("text").asText() + " " + p.path("entry").path("url").asText(""));
            default -> {
            }
        }
    }

    @Override
    public void close() throws IOException, InterruptedException {
        try {
            send("Browser.close");
        } catch (AssertionError e) {
            // the browser is ending anyway
        }
        if (!process.waitFor(10, TimeUnit.SECONDS)) {
            process.destroyForcibly();
            process.waitFor(10, TimeUnit.SECONDS);
        }
        try (Stream<Path> walk = Files.walk(profile)) {
            for (Path f : walk.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(f);
            }
        } catch (IOException e) {
            // a file the browser still writes: the folder is under target/ anyway
        }
    }

    /** Joins the WebSocket's text frames into messages: an answer completes its call, an event is kept. */
    private static final class Listener implements WebSocket.Listener {
        private final StringBuilder text = new StringBuilder();
        private volatile DevToolsChromium owner;

        @Override
        public CompletionStage<?> onText(WebSocket ws, CharSequence data, boolean last) {
            text.append(data);
            if (last) {
                try {
                    JsonNode m = JSON.readTree(text.toString());
                    if (m.has("id") && owner != null) {
                        CompletableFuture<JsonNode> f = owner.pending.remove(m.get("id").asInt());
                        if (f != null) {
                            f.complete(m);
                        }
                    } else if (owner != null) {
                        owner.event(m);
                    }
                } catch (IOException e) {
                    throw new IllegalStateException("DevTools sent no JSON", e);
                } finally {
                    text.setLength(0);
                }
            }
            ws.request(1);
            return null;
        }
    }
}
