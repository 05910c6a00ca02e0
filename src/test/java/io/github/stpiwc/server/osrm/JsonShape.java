package io.github.stpiwc.server.osrm;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

/**
 * The shape of two JSON answers compared: the same keys (as sets) in every object, and the same JSON
 * type at every place, arrays element by element over the elements both have. Numbers are one type,
 * integral or not (OSRM writes {@code 52}, we may write {@code 52.0}).
 */
final class JsonShape {

    /**
     * One place where the shapes differ.
     *
     * @param path    where, with array indices ({@code matchings[0].legs[2].annotation})
     * @param pattern the same with every index left out ({@code matchings[].legs[].annotation}): what a
     *                list of deliberate differences names
     * @param what    how they differ
     */
    record Difference(String path, String pattern, String what) {
        @Override
        public String toString() {
            return path + ": " + what;
        }
    }

    private JsonShape() {
    }

    /** The type of a node as compared: number, string, boolean, null, array or object. */
    static String type(JsonNode n) {
        if (n == null || n.isMissingNode()) {
            return "absent";
        }
        if (n.isNumber()) {
            return "number";
        }
        if (n.isTextual()) {
            return "string";
        }
        if (n.isBoolean()) {
            return "boolean";
        }
        if (n.isNull()) {
            return "null";
        }
        if (n.isArray()) {
            return "array";
        }
        if (n.isObject()) {
            return "object";
        }
        return n.getNodeType().toString().toLowerCase(java.util.Locale.ROOT);
    }

    /**
     * Every place where our answer's shape is not OSRM's.
     *
     * @param nullable patterns (as {@link Difference#pattern()}) where a {@code null} on one side against
     *                 any value on the other is an outcome of matching (a point one side matched and
     *                 the other did not), not a difference of shape
     */
    static List<Difference> compare(JsonNode ours, JsonNode theirs, Set<String> nullable) {
        List<Difference> out = new ArrayList<>();
        walk(ours, theirs, "", "", nullable, out);
        return out;
    }

    private static void walk(JsonNode ours, JsonNode theirs, String path, String pattern, Set<String> nullable,
                             List<Difference> out) {
        String a = type(ours);
        String b = type(theirs);
        if (!a.equals(b)) {
            if ((a.equals("null") || b.equals("null")) && nullable.contains(pattern)) {
                return;
            }
            out.add(new Difference(path, pattern, "ours is " + a + ", OSRM's is " + b));
            return;
        }
        if (a.equals("object")) {
            Set<String> keys = new TreeSet<>();
            ours.fieldNames().forEachRemaining(keys::add);
            theirs.fieldNames().forEachRemaining(keys::add);
            for (String k : keys) {
                String p = path.isEmpty() ? k : path + "." + k;
                String q = pattern.isEmpty() ? k : pattern + "." + k;
                if (!ours.has(k)) {
                    out.add(new Difference(p, q, "only OSRM's answer has it (" + type(theirs.get(k)) + ")"));
                } else if (!theirs.has(k)) {
                    out.add(new Difference(p, q, "only our answer has it (" + type(ours.get(k)) + ")"));
                } else {
                    walk(ours.get(k), theirs.get(k), p, q, nullable, out);
                }
            }
        } else if (a.equals("array")) {
            Iterator<JsonNode> x = ours.elements();
            Iterator<JsonNode> y = theirs.elements();
            int i = 0;
            while (x.hasNext() && y.hasNext()) {
                walk(x.next(), y.next(), path + "[" + i + "]", pattern + "[]", nullable, out);
                i++;
            }
        }
    }
}
