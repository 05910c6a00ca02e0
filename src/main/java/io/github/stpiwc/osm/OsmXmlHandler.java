package io.github.stpiwc.osm;

import ch.randelshofer.fastdoubleparser.JavaDoubleParser;
import io.github.stpiwc.InputException;
import io.github.stpiwc.network.DuplicateNodeException;
import io.github.stpiwc.network.Oneway;
import io.github.stpiwc.network.RoadNetworkBuilder;
import java.nio.file.Path;
import java.util.Arrays;
import org.xml.sax.Attributes;
import org.xml.sax.Locator;
import org.xml.sax.SAXException;
import org.xml.sax.SAXParseException;
import org.xml.sax.helpers.DefaultHandler;

/**
 * The SAX events of one OSM XML document, fed to a {@link RoadNetworkBuilder} as they come: each
 * {@code <node>}'s coordinates, each {@code <way>} the {@link RoadProfile} keeps (its node
 * references, highway class, name and oneway), each turn-restriction {@code <relation>}. A bad
 * value stops the parse with an {@link InputException} naming the line and column it is at
 * (wrapped in a {@link SAXParseException}, which {@link OsmReader} unwraps), and so does an element
 * that brings the nodes, ways, relations or tag strings past their budget ({@link LoadOptions}).
 * One per document.
 */
final class OsmXmlHandler extends DefaultHandler {

    private final Path file;
    private final RoadProfile profile;
    private final LoadOptions budgets;
    private Locator locator;

    private final RoadNetworkBuilder builder = new RoadNetworkBuilder();
    private long nodeCount;

    private long waysSeen;
    private long waysKept;
    private long relationsSeen;
    private long strings;
    private long wayLine;
    private long wayColumn;

    private boolean inWay;
    private long wayId;
    private long[] refs = new long[64];
    private int refCount;
    private final WayTags tags = new WayTags();
    private boolean inRelation;
    private long relationId;
    private final RestrictionTags relationTags = new RestrictionTags();
    private final RestrictionMembers members = new RestrictionMembers();

    OsmXmlHandler(Path file, RoadProfile profile, LoadOptions budgets) {
        this.file = file;
        this.profile = profile;
        this.budgets = budgets;
    }

    long line() {
        return locator == null ? 0 : locator.getLineNumber();
    }

    @Override
    public void setDocumentLocator(Locator locator) {
        this.locator = locator;
    }

    private SAXParseException fail(String problem) {
        return new SAXParseException(problem, locator,
                new InputException(file, locator.getLineNumber(), locator.getColumnNumber(), problem));
    }

    /** Refuses the element being read when it brings a count past its budget, as {@link PbfBudget} does a block. */
    private void budget(long count, long budget, String element, String what, InputException.Remedy remedy)
            throws SAXParseException {
        if (count > budget) {
            throw new SAXParseException(what, locator, new InputException(file, locator.getLineNumber(),
                    locator.getColumnNumber(), "map refused: the " + element + " here brings it to " + count + " "
                    + what + ", past the budget of " + budget, remedy));
        }
    }

    private long parseId(Attributes a, String element) throws SAXParseException {
        String v = a.getValue("id");
        if (v == null) {
            throw fail("<" + element + "> without id");
        }
        try {
            return Long.parseLong(v);
        } catch (NumberFormatException e) {
            throw fail("<" + element + "> id is not a whole number: " + InputException.excerpt(v));
        }
    }

    private double parseCoordinate(Attributes a, String key, double limit) throws SAXParseException {
        String v = a.getValue(key);
        if (v == null) {
            throw fail("<node> without " + key);
        }
        double d;
        try {
            // the same value as Double.parseDouble, without its garbage per number
            d = JavaDoubleParser.parseDouble(v);
        } catch (NumberFormatException e) {
            throw fail("<node> " + key + " is not a number: " + InputException.excerpt(v));
        }
        if (Double.isNaN(d) || Double.isInfinite(d)) {
            throw fail("<node> " + key + " is " + InputException.excerpt(v) + ", not a finite number");
        }
        if (!(d >= -limit && d <= limit)) {
            throw fail("<node> " + key + " " + d + " is outside [-" + (int) limit + ", " + (int) limit + "]");
        }
        return d;
    }

    @Override
    public void startElement(String uri, String localName, String qName, Attributes a) throws SAXException {
        switch (qName) {
            case "node" -> {
                budget(nodeCount + 1, budgets.maxNodes(), "node", "nodes", InputException.Remedy.MAP_NODES);
                long id = parseId(a, "node");
                double la = parseCoordinate(a, "lat", 90);
                double lo = parseCoordinate(a, "lon", 180);
                try {
                    builder.node(id, la, lo);
                } catch (DuplicateNodeException e) {
                    InputException refusal = OsmReader.duplicate(file, locator.getLineNumber(),
                            locator.getColumnNumber(), e);
                    throw new SAXParseException(refusal.problem(), locator, refusal);
                }
                nodeCount++;
            }
            case "way" -> {
                budget(waysSeen + 1, budgets.maxWays(), "way", "ways", InputException.Remedy.MAP_WAYS);
                inWay = true;
                wayLine = locator.getLineNumber();
                wayColumn = locator.getColumnNumber();
                wayId = parseId(a, "way");
                refCount = 0;
                tags.clear();
                waysSeen++;
            }
            case "nd" -> {
                if (inWay) {
                    String ref = a.getValue("ref");
                    if (ref == null) {
                        throw fail("<nd> without ref in way " + wayId);
                    }
                    if (refCount == refs.length) {
                        refs = Arrays.copyOf(refs, refCount * 2);
                    }
                    try {
                        refs[refCount++] = Long.parseLong(ref);
                    } catch (NumberFormatException e) {
                        throw fail("<nd> ref is not a whole number: " + InputException.excerpt(ref));
                    }
                }
            }
            case "tag" -> {
                strings += 2;
                budget(strings, budgets.maxStrings(), "tag", "strings (tag keys and values)",
                        InputException.Remedy.MAP_STRINGS);
                String k = inWay || inRelation ? a.getValue("k") : null;
                if (k != null && inWay) {
                    // the value is read only for the keys the profile looks at
                    int slot = WayTags.slot(k);
                    if (slot >= 0) {
                        tags.set(slot, a.getValue("v"));
                    }
                } else if (k != null && RestrictionTags.reads(k)) {
                    relationTags.set(k, a.getValue("v"));
                }
            }
            case "relation" -> {
                budget(++relationsSeen, budgets.maxRelations(), "relation", "relations",
                        InputException.Remedy.MAP_RELATIONS);
                inRelation = true;
                relationId = parseId(a, "relation");
                relationTags.clear();
                members.clear();
            }
            case "member" -> {
                if (inRelation) {
                    String ref = a.getValue("ref");
                    try {
                        members.add(a.getValue("type"), a.getValue("role"), ref == null ? -1 : Long.parseLong(ref));
                    } catch (NumberFormatException e) {
                        throw fail("<member> ref is not a whole number: " + InputException.excerpt(ref));
                    }
                }
            }
            default -> {
            }
        }
    }

    @Override
    public void endElement(String uri, String localName, String qName) {
        if (inRelation && "relation".equals(qName)) {
            inRelation = false;
            members.feed(relationId, relationTags.onlyForCars(), builder::restriction, builder::restrictionNotApplied);
        }
        if (inWay && "way".equals(qName)) {
            inWay = false;
            Oneway oneway = profile.directions(tags);
            if (oneway != null) {
                waysKept++;
                String name = tags.get(WayTags.NAME);
                try {
                    builder.way(wayId, tags.get(WayTags.HIGHWAY), name == null ? "" : name, oneway, refs, refCount,
                            wayLine, wayColumn);
                } catch (DuplicateNodeException e) {
                    // found sorting the nodes for this way: the copies are apart, the way is not at fault
                    throw OsmReader.duplicate(file, 0, 0, e);
                }
            }
        }
    }

    LoadedNetwork build(long bytes) {
        return OsmReader.finish(file, profile, builder, nodeCount, waysSeen, waysKept, bytes, 0,
                tags.valuesCut() + relationTags.valuesCut());
    }
}
