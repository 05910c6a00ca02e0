package io.github.stpiwc.server.live;

import io.github.stpiwc.InputException;
import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.matching.Matcher;
import io.github.stpiwc.matching.MatcherState;
import io.github.stpiwc.matching.Strategy;
import java.io.IOException;
import java.io.InputStream;
import java.io.ObjectInputFilter;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import java.io.OutputStream;
import java.io.Serializable;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;

/**
 * The live sessions across a restart: SIGTERM writes each live session's matcher state
 * ({@link Matcher#snapshot()}) and counts to {@code sessions.bin} in the state folder (written beside
 * it and moved in whole); the next start reads them back, and a vehicle's matches go on as if the
 * server had never stopped. The file names the map and the options it was written with, and is refused
 * for another. Once read it is renamed {@code sessions.restored}, so a later kill -9 never brings back
 * sessions that went on after it: kill -9 loses every session since the last start.
 */
public final class SessionStore {

    static final String FILE = "sessions.bin";
    static final String READ = "sessions.restored";

    /** What is written: the map's fingerprint, the options, the sessions. */
    record Saved(String map, MatchOptions options, List<SavedSession> sessions) implements Serializable {
    }

    /** One session as written. */
    record SavedSession(String id, Strategy strategy, MatcherState state, int fixes, int decided, int matched,
                        Instant lastTime, Instant created) implements Serializable {
    }

    private SessionStore() {
    }

    /** Writes the live sessions; returns how many. */
    public static int save(VehicleSessions live, Path dir) throws IOException {
        List<SavedSession> out = new ArrayList<>();
        for (VehicleSession s : live.all().values()) {
            synchronized (s) {
                if (!s.finished()) {
                    out.add(new SavedSession(s.id, s.strategy, s.matcher().snapshot(), s.fixes, s.decided, s.matched,
                            s.lastTime, s.created));
                }
            }
        }
        Files.createDirectories(dir);
        Path tmp = Files.createTempFile(dir, FILE, ".part");
        try (OutputStream os = Files.newOutputStream(tmp); ObjectOutputStream o = new ObjectOutputStream(os)) {
            o.writeObject(new Saved(fingerprint(live), live.context().options(), out));
        }
        Files.move(tmp, dir.resolve(FILE), StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        return out.size();
    }

    /**
     * Reads back the sessions a stop wrote, if any; returns how many.
     *
     * @throws InputException when the file is not readable, or is of another map or options
     */
    public static int restore(VehicleSessions live, Path dir) {
        Path file = dir.resolve(FILE);
        if (!Files.isRegularFile(file)) {
            return 0;
        }
        Saved saved;
        try (InputStream is = Files.newInputStream(file); ObjectInputStream in = new ObjectInputStream(is)) {
            in.setObjectInputFilter(ObjectInputFilter.Config.createFilter(
                    "io.github.stpiwc.**;java.lang.*;java.util.*;java.time.*;maxdepth=64;maxarray=100000000;!*"));
            saved = (Saved) in.readObject();
        } catch (IOException | ClassNotFoundException | ClassCastException e) {
            throw new InputException(file, 0, 0, "not a state file of this version's live sessions (" + e.getMessage()
                    + "); move it away to start without them");
        }
        if (!saved.map().equals(fingerprint(live)) || !saved.options().equals(live.context().options())) {
            throw new InputException(file, 0, 0, "written by a server of another map or other matching options ("
                    + saved.map() + "); start with the same --osm and options, or move the file away");
        }
        for (SavedSession s : saved.sessions()) {
            Matcher m = MapMatching.matcher(live.context().network(), s.strategy(), live.context().options());
            m.restore(s.state());
            VehicleSession v = new VehicleSession(s.id(), s.strategy(), m, s.created());
            v.fixes = s.fixes();
            v.decided = s.decided();
            v.matched = s.matched();
            v.lastTime = s.lastTime();
            live.put(v);
        }
        try {
            Files.move(file, dir.resolve(READ), StandardCopyOption.REPLACE_EXISTING);
        } catch (IOException e) {
            throw new InputException(file, 0, 0, "read, but cannot be renamed " + READ + " (" + e.getMessage() + ")");
        }
        return saved.sessions().size();
    }

    /** The map as a restore must find it again: its segments, nodes and extent. */
    private static String fingerprint(VehicleSessions live) {
        var n = live.context().network();
        return n.edges().size() + " segments, " + n.nodes().size() + " nodes, extent " + n.extent();
    }
}
