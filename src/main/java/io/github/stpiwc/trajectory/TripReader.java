package io.github.stpiwc.trajectory;

import io.github.stpiwc.InputException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;

/**
 * Reads a trip: the thesis's MATLAB Mobile export ({@code Timestamp;latitude;longitude;speed},
 * Italian-locale timestamps, {@code NaN} speed), a plain CSV ({@code ,} {@code ;} or tab, detected
 * from the header; columns {@code latitude|lat}, {@code longitude|lon|lng}, {@code timestamp|time},
 * optional {@code speed}), or a GPX 1.0/1.1 track ({@code .gpx}). This class finds the files of a
 * folder, reads the bytes, checks the encoding and tells CSV from GPX; the rows are
 * {@link CsvTripReader}'s (with {@link CsvLayout}'s columns), the track points {@link GpxTripReader}'s.
 */
public final class TripReader {

    private final TripOptions options;

    public TripReader(TripOptions options) {
        this.options = options;
    }

    /**
     * Reads every fix of a trip file, in file order. A file that is well formed but holds no fix
     * (a CSV header only, a GPX without track points) gives an empty trajectory: whether that is
     * enough to work on is the caller's call.
     *
     * @throws InputException naming the file, line and problem when the file cannot be read as a
     *                        trip, or when it holds several trips (a CSV's trip column, a GPX's
     *                        several tracks: read those with {@link #readAll})
     */
    public Trajectory read(Path file) {
        List<Trajectory> trips = readFile(file);
        if (trips.size() > 1) {
            // merging them would invent a jump from one trip's end to the next's start; keeping one,
            // drop the others without a word
            boolean gpx = file.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".gpx");
            throw new InputException(file, 0, 0, "holds " + trips.size() + " trips ("
                    + (gpx ? "a GPX track, <trk>, or route, <rte>, each" : "a trip column splits it")
                    + "): read them all at once");
        }
        return trips.get(0);
    }

    /**
     * Reads every trip of a file (a CSV whose trip column splits it gives one per trip, in the order
     * the trips first appear; a GPX one per track, or per route when it has no track) or of a folder (every {@code .csv} and {@code .gpx} in it, by name).
     *
     * @throws InputException naming the file, line and problem
     */
    public List<Trajectory> readAll(Path fileOrFolder) {
        if (!Files.isDirectory(fileOrFolder)) {
            return readFile(fileOrFolder);
        }
        return readFolder(fileOrFolder, false).trips();
    }

    /**
     * The trips of a folder, and what of it was not read.
     *
     * @param trips   the trips of its {@code .csv} and {@code .gpx} files, file by file in the order of their names
     * @param skipped the entries named so that are not read, in the same order: those that are not
     *                regular files (a named pipe, which reading would wait on forever; a folder; a link to
     *                nothing), and, when asked, the files that cannot be read as trips
     */
    public record Folder(List<Trajectory> trips, List<Skipped> skipped) {

        public Folder {
            trips = List.copyOf(trips);
            skipped = List.copyOf(skipped);
        }

        /** The files skipped because they could not be read as trips (not those that are not files). */
        public List<Skipped> unreadable() {
            return skipped.stream().filter(k -> k.error() != null).toList();
        }
    }

    /**
     * An entry of a folder not read.
     *
     * @param file  the entry
     * @param why   why, one line
     * @param error the reader's refusal of a file that could not be read as a trip; {@code null} for an
     *              entry that is not a regular file
     */
    public record Skipped(Path file, String why, InputException error) {
    }

    /**
     * Reads the trips of a folder (every {@code .csv} and {@code .gpx} in it, by name), never opening
     * an entry that is not a regular file, and saying which it skipped.
     *
     * @param goOnPastBadFiles whether a file that cannot be read as a trip is skipped (and said) rather
     *                         than stop the reading
     * @throws InputException naming the folder when it cannot be listed or holds no trip file; naming
     *                        a file, line and problem when one cannot be read and bad files are not skipped
     */
    public Folder readFolder(Path folder, boolean goOnPastBadFiles) {
        List<Path> entries = new ArrayList<>();
        try (DirectoryStream<Path> d = Files.newDirectoryStream(folder)) {
            for (Path p : d) {
                String n = p.getFileName().toString().toLowerCase(Locale.ROOT);
                if (n.endsWith(".csv") || n.endsWith(".gpx")) {
                    entries.add(p);
                }
            }
        } catch (IOException e) {
            throw new InputException(folder, 0, 0, "cannot list: " + e.getMessage(), e);
        }
        entries.sort(Comparator.comparing(p -> p.getFileName().toString()));
        List<Trajectory> trips = new ArrayList<>();
        List<Skipped> skipped = new ArrayList<>();
        int files = 0;
        for (Path p : entries) {
            if (!Files.isRegularFile(p)) {
                skipped.add(new Skipped(p, EntryKinds.of(p) + ", not a regular file", null));
                continue;
            }
            files++;
            try {
                trips.addAll(readFile(p));
            } catch (InputException e) {
                if (!goOnPastBadFiles) {
                    throw e;
                }
                skipped.add(new Skipped(p, e.getMessage(), e));
            }
        }
        if (files == 0) {
            throw new InputException(folder, 0, 0, "no .csv or .gpx file in the folder" + (skipped.isEmpty() ? ""
                    : " (" + skipped.size() + " entr" + (skipped.size() == 1 ? "y" : "ies") + " so named that "
                    + (skipped.size() == 1 ? "is" : "are") + " not a regular file, such as "
                    + skipped.get(0).file().getFileName() + ": " + skipped.get(0).why() + ")"));
        }
        return new Folder(trips, skipped);
    }

    /**
     * Reads every trip of a stream: CSV, or GPX when it starts as XML.
     *
     * @param name what messages call the stream (such as {@code -} for standard input)
     */
    public List<Trajectory> readAll(InputStream in, String name) {
        Path source = Path.of(name);
        byte[] bytes;
        try {
            bytes = in.readAllBytes();
        } catch (IOException e) {
            throw new InputException(source, 0, 0, "cannot read: " + e.getMessage(), e);
        }
        String head = new String(bytes, 0, Math.min(bytes.length, 200), StandardCharsets.UTF_8).stripLeading();
        if (head.startsWith("\uFEFF")) {
            head = head.substring(1).stripLeading();
        }
        refuseMap(source, bytes);
        refuseWebPage(source, bytes);
        if (head.startsWith("<")) {
            return new GpxTripReader(options).read(source, bytes);
        }
        return new CsvTripReader(options).read(source, decodeUtf8(source, bytes));
    }

    private List<Trajectory> readFile(Path file) {
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(file);
        } catch (NoSuchFileException e) {
            throw new InputException(file, 0, 0, "no such file");
        } catch (IOException e) {
            throw new InputException(file, 0, 0, "cannot read: " + e.getMessage(), e);
        }
        refuseMap(file, bytes);
        refuseWebPage(file, bytes);
        if (file.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".gpx")) {
            return new GpxTripReader(options).read(file, bytes);
        }
        return new CsvTripReader(options).read(file, decodeUtf8(file, bytes));
    }

    /**
     * Refuses an OSM map given as a trip (an easy mistake: both are files of the same run): a PBF
     * file, a gzip-compressed file, or XML whose root is {@code <osm>}, each by its first bytes.
     */
    static void refuseMap(Path file, byte[] bytes) {
        boolean pbf = bytes.length >= 15 && bytes[4] == 0x0a && bytes[5] == 9
                && "OSMHeader".equals(new String(bytes, 6, 9, StandardCharsets.US_ASCII));
        if (pbf) {
            throw new InputException(file, 0, 0, "this is an OSM map (PBF), not a trip: give it as the map (--osm)");
        }
        if (bytes.length >= 2 && (bytes[0] & 0xff) == 0x1f && (bytes[1] & 0xff) == 0x8b) {
            throw new InputException(file, 0, 0, "gzip-compressed data, not a trip (CSV or GPX): if it is an OSM map "
                    + "(.osm.gz), give it as the map (--osm); else decompress it");
        }
        String head = new String(bytes, 0, Math.min(bytes.length, 1000), StandardCharsets.UTF_8);
        if (OSM_ROOT.matcher(head).find()) {
            throw new InputException(file, 0, 0, "this is an OSM map (XML), not a trip: give it as the map (--osm)");
        }
    }

    /**
     * Refuses a web page saved as a trip (a download that brought an error or login page instead of
     * the file), by its first bytes: no column of it holds a latitude, so naming columns cannot help.
     */
    static void refuseWebPage(Path file, byte[] bytes) {
        String head = new String(bytes, 0, Math.min(bytes.length, 1000), StandardCharsets.UTF_8);
        if (HTML_ROOT.matcher(head).find()) {
            throw new InputException(file, 1, 0, "an HTML page, not a trip (CSV or GPX): a download that saved a web "
                    + "page (an error or login page?) instead of the file; download it again");
        }
    }

    /** The start of an HTML page: a doctype or an html, head or body element, after comments. */
    private static final java.util.regex.Pattern HTML_ROOT = java.util.regex.Pattern.compile(
            "\\A\\uFEFF?\\s*(<\\?xml[^>]*>\\s*)?(<!--.*?-->\\s*)*<(!doctype\\s+html|html|head|body)[\\s>]",
            java.util.regex.Pattern.DOTALL | java.util.regex.Pattern.CASE_INSENSITIVE);

    /** The root element of OSM XML, after the XML declaration and comments. */
    private static final java.util.regex.Pattern OSM_ROOT = java.util.regex.Pattern.compile(
            "\\A\\uFEFF?\\s*(<\\?xml[^>]*>\\s*)?(<!--.*?-->\\s*)*<osm[\\s>]", java.util.regex.Pattern.DOTALL);

    /**
     * The text of a UTF-8 file (a BOM is dropped); any other encoding is refused, naming the line of
     * the first byte that is not UTF-8.
     */
    static String decodeUtf8(Path file, byte[] bytes) {
        ByteBuffer in = ByteBuffer.wrap(bytes);
        CharBuffer out = CharBuffer.allocate(bytes.length);
        CoderResult result = StandardCharsets.UTF_8.newDecoder()
                .onMalformedInput(CodingErrorAction.REPORT)
                .onUnmappableCharacter(CodingErrorAction.REPORT)
                .decode(in, out, true);
        if (result.isError()) {
            int badByte = in.position();
            long line = 1;
            for (int i = 0; i < badByte; i++) {
                if (bytes[i] == '\n') {
                    line++;
                }
            }
            throw new InputException(file, line, 0, String.format(Locale.ROOT,
                    "not UTF-8 text (byte 0x%02X; Latin-1 or another encoding?): re-save the file as UTF-8",
                    bytes[badByte] & 0xff));
        }
        String text = out.flip().toString();
        return text.startsWith("\uFEFF") ? text.substring(1) : text;
    }
}
