package io.github.stpiwc.server.page;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.server.Endpoint;
import io.github.stpiwc.server.HttpAnswer;
import java.nio.charset.StandardCharsets;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** The page, its script and its style: types, caching, and the routes of every endpoint. */
class PageAssetsTest {

    private final List<Endpoint> page = MatchPage.endpoints(Andorra.context());

    @Test
    void thePageIsRevalidatedAndAsksItsFilesByHash() {
        HttpAnswer a = Andorra.get(page, "/");
        assertEquals(200, a.status());
        assertEquals("text/html; charset=utf-8", a.contentType());
        assertEquals("no-cache", a.headers().get("Cache-Control"));
        assertTrue(a.headers().get("Content-Security-Policy").contains("script-src 'self'"));
        assertEquals("nosniff", a.headers().get("X-Content-Type-Options"));
        String html = new String(a.body(), StandardCharsets.UTF_8);
        String hash = new PageAssets().scriptHash();
        assertTrue(html.contains("<script src=\"page.js?v=" + hash + "\" defer></script>"), html);
        assertTrue(html.matches("(?s).*href=\"page\\.css\\?v=[0-9a-f]{12}\".*"));
        assertFalse(html.contains("{{"), "every placeholder filled");
        assertTrue(html.contains("id=\"status\""));
        assertTrue(html.contains("<code>lon,lat</code>"), "the page says the order of pasted coordinates");
    }

    @Test
    void theScriptAndStyleAskedByHashAreKeptAYear() {
        String hash = new PageAssets().scriptHash();
        HttpAnswer js = Andorra.get(page, "/page.js", "v", hash);
        assertEquals("text/javascript; charset=utf-8", js.contentType());
        assertEquals("public, max-age=31536000, immutable", js.headers().get("Cache-Control"));
        assertTrue(new String(js.body(), StandardCharsets.UTF_8).contains("'use strict';"));
        assertEquals("no-cache", Andorra.get(page, "/page.js").headers().get("Cache-Control"),
                "asked without its hash, or by an old one");
        assertEquals("no-cache", Andorra.get(page, "/page.js", "v", "000000000000").headers().get("Cache-Control"));
        HttpAnswer css = Andorra.get(page, "/page.css");
        assertEquals("text/css; charset=utf-8", css.contentType());
        assertEquals(200, css.status());
    }

    @Test
    void eachEndpointHasItsOwnNameRouteAndMethod() {
        Set<String> names = new HashSet<>();
        for (Endpoint e : page) {
            assertTrue(names.add(e.name()), "one name each: " + e.name());
        }
        assertEquals(Set.of("page", "page-script", "page-style", "map", "roads", "trip-match"), names);
        Endpoint match = page.stream().filter(e -> e.name().equals("trip-match")).findFirst().orElseThrow();
        assertEquals(Set.of("POST"), match.methods());
        assertTrue(match.answers("/v1/trips/match"));
        assertFalse(match.answers("/v1/trips/match/x"));
        for (String path : new String[] {"/", "/page.js", "/page.css", "/v1/map", "/v1/roads", "/v1/trips/match"}) {
            assertEquals(1, page.stream().filter(e -> e.answers(path)).count(), path);
        }
        assertFalse(page.stream().anyMatch(e -> e.answers("/page.jsx") || e.answers("/index.html")));
    }
}
