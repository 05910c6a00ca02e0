package io.github.stpiwc.fleet;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import org.apache.flink.api.common.typeinfo.TypeInformation;
import org.apache.flink.configuration.Configuration;
import org.apache.flink.connector.file.src.reader.SimpleStreamFormat;
import org.apache.flink.connector.file.src.reader.StreamFormat;
import org.apache.flink.core.fs.FSDataInputStream;

/**
 * The lines of a fleet file as fixes, each bad line as its reason with the file name and line number.
 * Not splittable: a restored reader reads the file again from its start and skips what was read, so
 * line numbers stay right after a restart.
 */
final class FixFileFormat extends SimpleStreamFormat<FixInput> {

    private static final long serialVersionUID = 1L;
    private final String name;

    /** @param name what messages call the file */
    FixFileFormat(String name) {
        this.name = name;
    }

    @Override
    public StreamFormat.Reader<FixInput> createReader(Configuration config, FSDataInputStream stream) {
        BufferedReader in = new BufferedReader(new InputStreamReader(stream, StandardCharsets.UTF_8));
        return new StreamFormat.Reader<>() {
            private long line;

            @Override
            public FixInput read() throws IOException {
                String text;
                while ((text = in.readLine()) != null) {
                    line++;
                    if (!FixCsv.isHeaderOrBlank(text)) {
                        return FixCsv.parse(text, name, line, System.currentTimeMillis());
                    }
                }
                return null;
            }

            @Override
            public void close() throws IOException {
                in.close();
            }
        };
    }

    @Override
    public TypeInformation<FixInput> getProducedType() {
        return TypeInformation.of(FixInput.class);
    }
}
