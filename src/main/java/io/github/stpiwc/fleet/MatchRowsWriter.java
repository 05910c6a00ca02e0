package io.github.stpiwc.fleet;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import org.apache.flink.api.common.serialization.BulkWriter;
import org.apache.flink.core.fs.FSDataOutputStream;

/**
 * Writes matched rows as CSV part files, each with its header: a part file is complete when the
 * checkpoint that commits it completes (the file sink rolls bulk formats on every checkpoint).
 */
final class MatchRowsWriter implements BulkWriter<MatchRow> {

    private static final byte[] NEWLINE = {'\n'};
    private final FSDataOutputStream out;

    private MatchRowsWriter(FSDataOutputStream out) throws IOException {
        this.out = out;
        out.write(MatchRow.header().getBytes(StandardCharsets.UTF_8));
        out.write(NEWLINE);
    }

    /** The factory the file sink takes. */
    static BulkWriter.Factory<MatchRow> factory() {
        return MatchRowsWriter::new;
    }

    @Override
    public void addElement(MatchRow row) throws IOException {
        out.write(row.line().getBytes(StandardCharsets.UTF_8));
        out.write(NEWLINE);
    }

    @Override
    public void flush() throws IOException {
        out.flush();
    }

    @Override
    public void finish() throws IOException {
        out.flush();
    }
}
