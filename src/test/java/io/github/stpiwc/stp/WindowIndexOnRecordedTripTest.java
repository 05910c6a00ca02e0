package io.github.stpiwc.stp;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.SegmentIndex;
import io.github.stpiwc.osm.OsmReader;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import io.github.stpiwc.trajectory.TripReader;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The grid, the STR-tree and the thesis's full scan give the same candidates, window by window. */
class WindowIndexOnRecordedTripTest {

    @Test
    void indexedAndFullScanWindowsYieldTheSameCandidatesOnARecordedTrip() {
        Path dir = Path.of("data/kubicka/00000051");
        RoadNetwork n = new OsmReader(RoadProfile.CAR).read(dir.resolve("map.osm"));
        Trajectory trip = new TripReader(TripOptions.defaults()).read(dir.resolve("track.csv"));
        StpParameters scan = StpParameters.defaults().withIndex(SegmentIndex.NONE);
        CandidateCollector full = new CandidateCollector(n, scan);
        CandidateCollector grid = new CandidateCollector(n, scan.withIndex(SegmentIndex.GRID));
        CandidateCollector tree = new CandidateCollector(n, scan.withIndex(SegmentIndex.STRTREE));
        int windows = 0;
        int candidates = 0;
        List<GpsFix> f = trip.fixes();
        for (int j = 0; j + 1 < f.size(); j++) {
            if (!(f.get(j).secondsTo(f.get(j + 1)) > 0)) {
                continue;
            }
            StpWindow w = StpWindow.between(f.get(j), f.get(j + 1), scan);
            Candidates expected = full.collect(w);
            for (CandidateCollector c : new CandidateCollector[] {grid, tree}) {
                Candidates got = c.collect(w);
                assertEquals(expected.window().growths(), got.window().growths(), "window " + j);
                assertEquals(expected.size(), got.size(), "window " + j + ": each segment once");
                assertEquals(new HashSet<RoadEdge>(expected.segments()), new HashSet<RoadEdge>(got.segments()),
                        "window " + j);
            }
            windows++;
            candidates += expected.size();
        }
        assertEquals(983, windows);
        assertTrue(candidates > windows, "windows with several candidates are compared too");
    }
}
