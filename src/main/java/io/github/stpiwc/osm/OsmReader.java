package io.github.stpiwc.osm;

import io.github.stpiwc.InputException;
import io.github.stpiwc.network.DuplicateNodeException;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.RoadNetworkBuilder;
import io.github.stpiwc.xml.SecureXml;
import java.io.BufferedInputStream;
import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import org.xml.sax.SAXException;
import org.xml.sax.SAXParseException;

/**
 * Reads OSM XML ({@code .osm}, or gzip-compressed {@code .osm.gz}) or OSM PBF ({@code .osm.pbf}, see
 * {@link PbfReader}), each recognised by its content, into a {@link RoadNetwork} (spec section 2). XML
 * is read in one streaming SAX pass: node coordinates go to primitive arrays, and each way the
 * {@link RoadProfile} keeps becomes segments as soon as it is read, while a second thread fills
 * the graph (see {@link RoadNetworkBuilder}). The parser is {@link SecureXml}'s: it refuses
 * any DOCTYPE, so external entities (XXE) are never resolved and entity expansion cannot explode.
 * XML and gzip are read within the budgets of {@link LoadOptions} as PBF is: the bytes inflated and
 * the bytes of one tag as the parser reads them ({@link XmlGuard}), the elements as they come
 * ({@link OsmXmlHandler}); gzip members are read by {@link GzipMembers}, which refuses bytes after
 * the last member, and gzip of gzip or of PBF is refused saying so.
 */
public final class OsmReader {

    private final RoadProfile profile;
    private final LoadOptions budgets;

    /** A reader with the default budgets ({@link LoadOptions#defaults()}). */
    public OsmReader(RoadProfile profile) {
        this(profile, LoadOptions.defaults());
    }

    /** A reader that keeps to the budgets given, in PBF and XML alike. */
    public OsmReader(RoadProfile profile, LoadOptions budgets) {
        this.profile = profile;
        this.budgets = java.util.Objects.requireNonNull(budgets, "budgets");
    }

    /**
     * Reads the road network of a file.
     *
     * @throws InputException when the file is missing, not (gzip of) OSM XML nor OSM PBF, malformed,
     *                        or holds no road for the profile; the message names file, line and
     *                        column (for PBF, the block and its byte offset)
     */
    public RoadNetwork read(Path file) {
        return load(file).network();
    }

    /**
     * Reads the road network of a file, with what reading it kept and dropped.
     *
     * @throws InputException as {@link #read(Path)}
     */
    public LoadedNetwork load(Path file) {
        try (InputStream raw = Files.newInputStream(file)) {
            return load(raw, file);
        } catch (NoSuchFileException e) {
            throw new InputException(file, 0, 0, "no such file");
        } catch (IOException e) {
            throw new InputException(file, 0, 0, "cannot read: " + e.getMessage(), e);
        }
    }

    /**
     * Reads the road network of a stream of OSM XML, plain or gzip-compressed, or of OSM PBF
     * (recognised by its content), with what reading it kept and dropped. The stream is read to its end, not closed.
     *
     * @param in   the stream
     * @param name what messages call the stream (a file name, a URL)
     * @throws InputException as {@link #read(Path)}, naming {@code name}
     */
    public LoadedNetwork load(InputStream in, String name) {
        return load(in, Path.of(name));
    }

    private LoadedNetwork load(InputStream source, Path file) {
        OsmXmlHandler handler = new OsmXmlHandler(file, profile, budgets);
        boolean gzip = false;
        ByteCounter counted = new ByteCounter(source);
        try {
            InputStream raw = new BufferedInputStream(counted, 1 << 16);
            raw.mark(1);
            if (raw.read() < 0) {
                throw new InputException(file, 1, 0, "empty file: expected OSM XML (<osm> with <node> and <way>)");
            }
            raw.reset();
            raw.mark(PbfFraming.SIGNATURE_BYTES);
            byte[] head = raw.readNBytes(PbfFraming.SIGNATURE_BYTES);
            raw.reset();
            if (PbfFraming.isPbf(head)) {
                return new PbfReader(profile, budgets, file).read(raw, () -> counted.count);
            }
            gzip = isGzip(file, raw);
            InputStream in = raw;
            if (gzip) {
                in = new BufferedInputStream(new GzipMembers(raw), 1 << 16);
                refuseCompressedContent(file, in);
            }
            XmlGuard xml = new XmlGuard(in, budgets);
            SecureXml.newParser().parse(xml, handler);
            // the rest of the stream, which the parser need not read: a gzip trailer and what follows it
            xml.transferTo(OutputStream.nullOutputStream());
        } catch (SAXParseException e) {
            if (e.getException() instanceof InputException ie) {
                throw ie;
            }
            if (e.getException() instanceof MapRefusal r) {
                throw r.refusal(file);
            }
            throw new InputException(file, e.getLineNumber(), e.getColumnNumber(), SecureXml.describe(e.getMessage()), e);
        } catch (SAXException e) {
            if (e.getException() instanceof MapRefusal r) {
                throw r.refusal(file);
            }
            throw new InputException(file, 0, 0, "not OSM XML: " + e.getMessage(), e);
        } catch (MapRefusal e) {
            throw e.refusal(file);
        } catch (IOException e) {
            throw new InputException(file, handler.line(), 0, (gzip ? "corrupt or truncated gzip data: "
                    : "cannot read: ") + e.getMessage(), e);
        }
        return handler.build(counted.count);
    }

    /**
     * Refuses gzip whose content is gzip again, or PBF, rather than read it as XML (which would
     * call it "not UTF-8 text"): each said in words with the fix.
     */
    private static void refuseCompressedContent(Path file, InputStream inflated) throws IOException {
        inflated.mark(PbfFraming.SIGNATURE_BYTES);
        byte[] head = inflated.readNBytes(PbfFraming.SIGNATURE_BYTES);
        inflated.reset();
        if (head.length >= 2 && (head[0] & 0xff) == 0x1f && (head[1] & 0xff) == 0x8b) {
            throw new InputException(file, 0, 0, "gzip-compressed twice: what it inflates to is gzip again (decompress "
                    + "it once: gunzip -c " + file.getFileName() + " > map.osm.gz)");
        }
        if (PbfFraming.isPbf(head)) {
            throw new InputException(file, 0, 0, "a gzip-compressed PBF file: PBF blocks are compressed already "
                    + "(decompress it: gunzip -c " + file.getFileName() + " > map.osm.pbf)");
        }
    }

    /**
     * Whether a file is OSM PBF, by its content (as {@link #load(Path)} recognises it).
     *
     * @throws InputException when the file cannot be read
     */
    public static boolean isPbf(Path file) {
        try (InputStream in = Files.newInputStream(file)) {
            return PbfFraming.isPbf(in.readNBytes(PbfFraming.SIGNATURE_BYTES));
        } catch (NoSuchFileException e) {
            throw new InputException(file, 0, 0, "no such file");
        } catch (IOException e) {
            throw new InputException(file, 0, 0, "cannot read: " + e.getMessage(), e);
        }
    }

    /** Counts the bytes read through it, as stored (compressed, for gzip). */
    private static final class ByteCounter extends FilterInputStream {
        long count;

        ByteCounter(InputStream in) {
            super(in);
        }

        @Override
        public int read() throws IOException {
            int b = super.read();
            if (b >= 0) {
                count++;
            }
            return b;
        }

        @Override
        public int read(byte[] b, int off, int len) throws IOException {
            int n = super.read(b, off, len);
            if (n > 0) {
                count += n;
            }
            return n;
        }

        @Override
        public long skip(long n) throws IOException {
            long k = super.skip(n);
            count += Math.max(0, k);
            return k;
        }
    }

    /** Whether the stream starts with gzip's magic bytes; a {@code .gz} file that does not is refused. */
    private static boolean isGzip(Path file, InputStream raw) throws IOException {
        raw.mark(2);
        int b0 = raw.read();
        int b1 = raw.read();
        raw.reset();
        boolean gzipMagic = b0 == 0x1f && b1 == 0x8b;
        if (!gzipMagic && file.getFileName().toString().endsWith(".gz")) {
            throw new InputException(file, 0, 0, "named .gz but not gzip-compressed (rename it to .osm if it is "
                    + "plain XML)");
        }
        return gzipMagic;
    }

    /**
     * The refusal of a map that gives a node twice with other coordinates, at the line and column
     * of the later copy where known (0 when the copies were found apart, sorting the nodes).
     */
    static InputException duplicate(Path file, long line, long column, DuplicateNodeException e) {
        return new InputException(file, line, column, e.getMessage());
    }

    /**
     * The network a reader fed to a builder, with its load report.
     *
     * @throws InputException when the network has no segment: names the first kept way that gave
     *                        none, or the profile (the map may hold only roads of another profile)
     */
    static LoadedNetwork finish(Path file, RoadProfile profile, RoadNetworkBuilder builder, long nodeCount,
                                long waysSeen, long waysKept, long bytes, long unknownBlocks, long tagValuesCut) {
        RoadNetwork network;
        try {
            network = builder.build(profile.cliName());
        } catch (DuplicateNodeException e) {
            throw duplicate(file, 0, 0, e);
        }
        long empty = builder.waysWithoutNodes();
        OsmLoadReport report = new OsmLoadReport(nodeCount, waysSeen, waysKept, builder.waysCut(), empty,
                builder.nodeCount(), builder.segmentCount(), bytes, builder.waysWithoutSegment(), unknownBlocks,
                tagValuesCut, builder.duplicateNodes(), builder.duplicateWays());
        if (builder.segmentCount() == 0) {
            String problem = "no road segment for profile '" + profile.cliName() + "': " + waysSeen
                    + " ways seen, " + waysKept + " kept by the profile, " + empty
                    + " of those without two known nodes" + report.dropped();
            RoadNetworkBuilder.WayOrigin first = builder.firstWayWithoutSegment();
            if (first != null) {
                throw new InputException(file, first.line(), first.column(), problem + " (way "
                        + first.wayId() + (first.line() > 0 ? " here" : "") + " names " + first.nodeCount()
                        + " nodes, fewer than two of them in the file: is the extract cut?)");
            }
            throw new InputException(file, 0, 0, problem, profile == RoadProfile.CAR && waysSeen > 0
                    ? InputException.Remedy.PROFILE_ALL : InputException.Remedy.NONE);
        }
        return new LoadedNetwork(network, report);
    }
}
