import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.matching.Matcher;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import java.io.ByteArrayOutputStream;
import java.io.ObjectOutputStream;
import java.nio.file.Path;
import java.util.List;

/**
 * TP online on a vehicle that stands with its GPS on: a trip's first 100 fixes, then N fixes a second
 * apart at the 100th's place, jittering by 0.1 m. Prints, four times, the time taken so far, the points
 * given out and the size of the matcher's state as a streaming engine checkpoints it (Java
 * serialization), with TP's defaults but --tp-max-wait.
 *
 * usage, from the project root, after `mvn -o -B -q -DskipTests package`:
 *   javac -cp target/stp-iwc.jar -d /tmp/standing src/test/scripts/StandingVehicle.java
 *   java -cp target/stp-iwc.jar:/tmp/standing StandingVehicle MAP TRIP N [MAX_WAIT_S]
 */
public class StandingVehicle {
    public static void main(String[] args) throws Exception {
        var network = MapMatching.loadNetwork(Path.of(args[0]), RoadProfile.CAR).network();
        Trajectory trip = MapMatching.readTrip(Path.of(args[1]), TripOptions.defaults());
        int n = Integer.parseInt(args[2]);
        MatchOptions options = MatchOptions.defaults();
        if (args.length > 3) {
            options = options.withTp(options.tp().withMaxWait(Double.parseDouble(args[3])));
        }
        Matcher m = MapMatching.matcher(network, Strategy.TP, options);
        List<GpsFix> fixes = trip.fixes();
        int out = 0;
        for (int i = 0; i < 100; i++) {
            out += m.update(fixes.get(i)).size();
        }
        GpsFix at = fixes.get(99);
        long t0 = System.nanoTime();
        for (int i = 0; i < n; i++) {
            GpsFix f = new GpsFix(100 + i, at.time().plusSeconds(1 + i), at.latDeg() + (i % 2) * 1e-6, at.lonDeg(), 0, 0);
            out += m.update(f).size();
            if ((i + 1) % Math.max(1, n / 4) == 0) {
                ByteArrayOutputStream bytes = new ByteArrayOutputStream();
                try (ObjectOutputStream o = new ObjectOutputStream(bytes)) {
                    o.writeObject(m.snapshot());
                }
                System.out.printf("%d s standing: %.2f s taken, %d points given out of %d, state %d bytes%n", i + 1,
                        (System.nanoTime() - t0) / 1e9, out, 100 + i + 1, bytes.size());
            }
        }
    }
}
