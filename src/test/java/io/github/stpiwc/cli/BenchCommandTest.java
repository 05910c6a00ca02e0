package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code bench} prints and writes every figure the benchmark promises, as measured numbers. */
class BenchCommandTest {

    private static final String DIR = "data/kubicka/00000006/";

    @Test
    void jsonHoldsTheLoadFiguresAndTheFiguresOfEachVariant(@TempDir Path tmp) throws Exception {
        Path json = tmp.resolve("bench.json");
        CliRun run = CliRun.of("bench", "--osm", DIR + "map.osm", "--trip", DIR + "track.csv", "--load-runs", "3",
                "--warmup", "0", "--passes", "1", "--full-scan-points", "20", "--variant", "AV", "--json",
                json.toString());
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        assertTrue(run.out().contains("median of 3 paired runs"), run.out());
        JsonNode f = new ObjectMapper().readTree(json.toFile());
        for (String key : List.of("load_s", "load_mb_per_s", "sax_only_s", "load_to_sax_paired_median",
                "heap_after_load_mb")) {
            assertTrue(f.path(key).isNumber() && f.path(key).asDouble() > 0, key + " in " + f);
        }
        // the map's size over the best load time
        assertEquals(f.path("map_bytes").asDouble() / 1e6 / f.path("load_s").asDouble(),
                f.path("load_mb_per_s").asDouble(), 1e-9);
        JsonNode av = f.path("variants").path("AV");
        for (String key : List.of("points_per_s", "p50_us", "p99_us", "fullscan_points_per_s",
                "state_mean_bytes", "state_max_bytes")) {
            assertTrue(av.path(key).isNumber() && av.path(key).asDouble() > 0, key + " in " + av);
        }
        assertTrue(av.path("p50_us").asDouble() <= av.path("p99_us").asDouble(), av.toString());
        assertEquals(1, f.path("variants").size(), "only the variant asked for");
    }

    @Test
    void aMapThatIsNotXmlIsBadInputNotAnInternalError(@TempDir Path tmp) throws Exception {
        Path map = Files.writeString(tmp.resolve("cut.osm"), "<osm><node id=\"1\" lat=\"1\" lon=\"1\">");
        CliRun run = CliRun.of("bench", "--osm", map.toString(), "--trip", DIR + "track.csv", "--load-runs", "1");
        assertEquals(ExitCodes.BAD_INPUT, run.exitCode(), run.err());
        assertTrue(run.err().startsWith("stp-iwc: " + map + ":"), run.err());
        assertEquals(1, run.err().lines().count(), run.err());
    }
}
