package io.github.stpiwc.server.valhalla;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;

/**
 * The key tree of a JSON answer: every path to a value ({@code edges[].way_id}: the elements of an
 * array share one path) with the JSON types found there ({@code object}, {@code array},
 * {@code string}, {@code number}, {@code boolean}, {@code null}).
 */
final class KeyTrees {

    private KeyTrees() {
    }

    /** The paths of a JSON value and their types, the root's path being empty. */
    static Map<String, Set<String>> of(JsonNode root) {
        Map<String, Set<String>> out = new TreeMap<>();
        walk("", root, out);
        out.remove("");
        return out;
    }

    private static void walk(String path, JsonNode v, Map<String, Set<String>> out) {
        out.computeIfAbsent(path, k -> new TreeSet<>()).add(type(v));
        if (v.isObject()) {
            v.fields().forEachRemaining(e -> walk(path.isEmpty() ? e.getKey() : path + "." + e.getKey(), e.getValue(),
                    out));
        } else if (v.isArray()) {
            for (JsonNode e : v) {
                walk(path + "[]", e, out);
            }
        }
    }

    /** The JSON type of a value. */
    static String type(JsonNode v) {
        if (v.isObject()) {
            return "object";
        }
        if (v.isArray()) {
            return "array";
        }
        if (v.isTextual()) {
            return "string";
        }
        if (v.isNumber()) {
            return "number";
        }
        if (v.isBoolean()) {
            return "boolean";
        }
        return "null";
    }

    /** Whether a path is one of the prefixes or lies under one ({@code edges[].end_node} covers its subtree). */
    static boolean under(String path, Set<String> prefixes) {
        for (String p : prefixes) {
            if (path.equals(p) || path.startsWith(p + ".") || path.startsWith(p + "[]")) {
                return true;
            }
        }
        return false;
    }
}
