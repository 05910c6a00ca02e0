package io.github.stpiwc.server.page;

import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpCall;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import java.util.Map;

/**
 * The page's files, read once from the jar: {@code page.html} (with its script's and style's
 * addresses stamped with their content hash), {@code page.js} and {@code page.css}. The page is
 * revalidated on every load; the script and style asked by their current hash are kept a year, as
 * a new build asks them by another hash.
 */
final class PageAssets {

    /** How long the script and style asked by their hash may be kept [s]: a year. */
    static final long IMMUTABLE_S = 365L * 24 * 3600;

    /** The page loads nothing but its own script, style and JSON: no inline script, no other site. */
    static final String CSP = "default-src 'none'; script-src 'self'; style-src 'self'; connect-src 'self'; "
            + "img-src 'self' data:; base-uri 'none'; form-action 'none'; frame-ancestors 'none'";

    private final byte[] html;
    private final byte[] script;
    private final byte[] style;
    private final String scriptHash;
    private final String styleHash;

    PageAssets() {
        script = resource("page.js");
        style = resource("page.css");
        scriptHash = hash(script);
        styleHash = hash(style);
        html = new String(resource("page.html"), StandardCharsets.UTF_8)
                .replace("{{script}}", "page.js?v=" + scriptHash)
                .replace("{{style}}", "page.css?v=" + styleHash)
                .getBytes(StandardCharsets.UTF_8);
    }

    /** {@code GET /}: the page, revalidated on every load. */
    HttpAnswer page(HttpCall call) {
        return new HttpAnswer(200, "text/html; charset=utf-8", html, Map.of("Cache-Control", "no-cache",
                "Content-Security-Policy", CSP, "X-Content-Type-Options", "nosniff", "Referrer-Policy", "no-referrer"),
                0);
    }

    /** {@code GET /page.js}: kept a year when asked by its current hash ({@code ?v=}), else revalidated. */
    HttpAnswer script(HttpCall call) {
        return asset("text/javascript; charset=utf-8", script, scriptHash, call.param("v"));
    }

    /** {@code GET /page.css}: as {@link #script}. */
    HttpAnswer style(HttpCall call) {
        return asset("text/css; charset=utf-8", style, styleHash, call.param("v"));
    }

    private static HttpAnswer asset(String type, byte[] body, String hash, String asked) {
        String cache = hash.equals(asked) ? "public, max-age=" + IMMUTABLE_S + ", immutable" : "no-cache";
        return new HttpAnswer(200, type, body, Map.of("Cache-Control", cache, "X-Content-Type-Options", "nosniff"),
                0);
    }

    /** The hash the page asks its script by. */
    String scriptHash() {
        return scriptHash;
    }

    private static byte[] resource(String name) {
        try (InputStream in = PageAssets.class.getResourceAsStream(name)) {
            if (in == null) {
                throw new IllegalStateException("the page's " + name + " is missing from the jar");
            }
            return in.readAllBytes();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read the page's " + name, e);
        }
    }

    /** The first 12 hex digits of the SHA-256 of {@code bytes}. */
    private static String hash(byte[] bytes) {
        try {
            return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(bytes)).substring(0, 12);
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("no SHA-256 in this JVM", e);
        }
    }
}
