package io.github.stpiwc.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.StringWriter;
import java.io.UncheckedIOException;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/** A rendered report as the tests read it: its HTML and the JSON data parsed back with Jackson. */
final class ReportPage {

    private static final Pattern DATA = Pattern.compile(
            "<script type=\"application/json\" id=\"" + HtmlReport.DATA_ELEMENT_ID + "\">(.*?)</script>", Pattern.DOTALL);
    private static final Pattern RAW_TEXT = Pattern.compile("(<(script|style)\\b[^>]*>).*?(</\\2>)", Pattern.DOTALL);
    private static final Pattern TAG = Pattern.compile("<(/?)([a-zA-Z][a-zA-Z0-9]*)\\b[^>]*>");
    private static final Pattern LAYER = Pattern.compile("<input type=\"checkbox\" checked data-layer=\"([^\"]+)\">");
    private static final Set<String> VOID = Set.of("meta", "input", "br", "link", "img", "hr");

    final String html;
    final JsonNode data;

    private ReportPage(String html, JsonNode data) {
        this.html = html;
        this.data = data;
    }

    static ReportPage render(ReportInput in) {
        return render(new HtmlReport(), in);
    }

    static ReportPage render(HtmlReport report, ReportInput in) {
        StringWriter w = new StringWriter();
        try {
            report.render(in, w);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return parse(w.toString());
    }

    static ReportPage parse(String html) {
        Matcher m = DATA.matcher(html);
        assertTrue(m.find(), "no data element");
        int start = m.start();
        assertTrue(!m.find(), "more than one data element");
        m = DATA.matcher(html);
        m.find(start);
        assertEquals(-1, m.group(1).indexOf('<'), "a '<' in the data could end its element or open a comment");
        try {
            return new ReportPage(html, new ObjectMapper().readTree(m.group(1)));
        } catch (IOException e) {
            throw new AssertionError("the embedded data is not JSON: " + e.getMessage(), e);
        }
    }

    /** The data-layer names of the layer checkboxes, in page order. */
    List<String> layers() {
        List<String> out = new ArrayList<>();
        Matcher m = LAYER.matcher(html);
        while (m.find()) {
            out.add(m.group(1));
        }
        return out;
    }

    /**
     * Fails unless the page starts with the HTML5 doctype and its elements (script and style
     * contents aside) nest properly under one html element with one head and one body.
     */
    void assertWellFormed() {
        assertTrue(html.startsWith("<!DOCTYPE html>\n"), "doctype");
        String markup = RAW_TEXT.matcher(html).replaceAll("$1$3");
        Deque<String> open = new ArrayDeque<>();
        List<String> topLevel = new ArrayList<>();
        List<String> htmlChildren = new ArrayList<>();
        Matcher m = TAG.matcher(markup);
        while (m.find()) {
            String name = m.group(2).toLowerCase();
            if (VOID.contains(name)) {
                continue;
            }
            if (m.group(1).isEmpty()) {
                if (open.isEmpty()) {
                    topLevel.add(name);
                } else if (open.size() == 1 && open.peek().equals("html")) {
                    htmlChildren.add(name);
                }
                open.push(name);
            } else {
                if (open.isEmpty() || !open.peek().equals(name)) {
                    fail("</" + name + "> closes <" + open.peek() + "> at offset " + m.start());
                }
                open.pop();
            }
        }
        assertTrue(open.isEmpty(), "unclosed elements: " + open);
        assertEquals(List.of("html"), topLevel);
        assertEquals(List.of("head", "body"), htmlChildren);
    }
}
