package io.github.stpiwc.server.routes;

import io.github.stpiwc.server.Endpoint;
import io.github.stpiwc.server.ServerContext;
import io.github.stpiwc.server.live.SessionStore;
import io.github.stpiwc.server.live.VehicleSessions;
import io.github.stpiwc.server.osrm.OsrmMatch;
import io.github.stpiwc.server.page.MatchPage;
import io.github.stpiwc.server.valhalla.TraceAttributes;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The endpoints {@code serve} answers, and the live sessions behind some of them: OSRM's match
 * service, the live vehicle sessions (restored from the state folder when it holds any), Valhalla's
 * trace_attributes and the page.
 */
public final class Routes {

    private final List<Endpoint> endpoints;
    private final VehicleSessions sessions;
    private final Path stateDir;
    private final int restored;

    private Routes(List<Endpoint> endpoints, VehicleSessions sessions, Path stateDir, int restored) {
        this.endpoints = List.copyOf(endpoints);
        this.sessions = sessions;
        this.stateDir = stateDir;
        this.restored = restored;
    }

    /**
     * Every endpoint of the server on a context.
     *
     * @throws io.github.stpiwc.InputException when the state folder holds sessions it cannot take back
     */
    public static Routes standard(ServerContext ctx) {
        VehicleSessions sessions = new VehicleSessions(ctx);
        Path dir = ctx.limits().stateDir();
        int restored = dir == null ? 0 : SessionStore.restore(sessions, dir);
        List<Endpoint> e = new ArrayList<>();
        e.add(OsrmMatch.endpoint(ctx));
        e.add(sessions.endpoint());
        e.add(TraceAttributes.endpoint(ctx));
        e.addAll(MatchPage.endpoints(ctx));
        return new Routes(e, sessions, dir, restored);
    }

    public List<Endpoint> endpoints() {
        return endpoints;
    }

    /** Live sessions at the moment. */
    public int liveSessions() {
        return sessions.live();
    }

    /** The part of the ready line that tells the sessions restored; empty when none. */
    public String restoredLine() {
        return stateDir == null ? "" : "; " + restored + " live session" + (restored == 1 ? "" : "s") + " restored from "
                + stateDir;
    }

    /** Ends the sessions' bookkeeping and writes the live ones to the state folder; returns what it says. */
    public String stop() {
        sessions.close();
        if (stateDir == null) {
            return "";
        }
        try {
            int n = SessionStore.save(sessions, stateDir);
            return "; " + n + " live session" + (n == 1 ? "" : "s") + " written to " + stateDir;
        } catch (IOException e) {
            return "; the live sessions could not be written to " + stateDir + ": " + e.getMessage();
        }
    }
}
