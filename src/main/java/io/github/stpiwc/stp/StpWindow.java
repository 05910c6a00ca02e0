package io.github.stpiwc.stp;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.geo.Longitude;
import io.github.stpiwc.geo.Planar;
import io.github.stpiwc.trajectory.GpsFix;

/**
 * The STP search window of two consecutive fixes (thesis section 2.2, equations 2-1 to 2-10 as
 * corrected by spec section 4): the bounding rectangle of the ellipse with foci P1 and P2 and
 * semi-major axis L, axis-aligned in a local frame whose origin is the midpoint of P1P2.
 *
 * @param frame          local metric frame, origin at the midpoint (xc, yc) of P1P2 (eq. 2-1, 2-2)
 * @param semiMajorM     L, the semi-major axis [m] (eq. 2-3, bounded)
 * @param halfFocalM     c = |P1P2| / 2 [m] (eq. 2-4 halved)
 * @param semiMinorM     l = sqrt(L² - c²), at least the min axis [m] (eq. 2-5)
 * @param thetaRad       θ = atan2(y2 - y1, x2 - x1), the direction of P1P2 [rad] (eq. 2-6)
 * @param halfWidthM     Ax, half the window's east-west side [m] (eq. 2-7, 2-8)
 * @param halfHeightM    Ay, half the window's north-south side [m] (eq. 2-9, 2-10)
 * @param speedMps       v1 as used: the reported speed at P1, or |P1P2| / Δt when that is missing
 * @param growths        how many times the window was doubled to find a candidate
 */
public record StpWindow(LocalFrame frame, double semiMajorM, double halfFocalM, double semiMinorM, double thetaRad,
                        double halfWidthM, double halfHeightM, double speedMps, int growths) {

    /**
     * The window of the pair (P1, P2), which must have Δt = t2 - t1 > 0 (spec section 4):
     * <ul>
     *   <li>L = min(max(v1·Δt, minDistance), maxAxis), and if L <= c (the fix jumped farther than
     *       speed allows) L = c + minDistance;</li>
     *   <li>l = max(sqrt(L² - c²), minAxis);</li>
     *   <li>Ax = sqrt(L²cos²θ + l²sin²θ), Ay = sqrt(L²sin²θ + l²cos²θ), each at least minAxis:
     *       2-7..2-10 with s = tan θ, so x1 = x2 and y1 = y2 need no special case.</li>
     * </ul>
     * A missing, negative or NaN speed is replaced by |P1P2| / Δt.
     *
     * @throws IllegalArgumentException when Δt <= 0
     */
    public static StpWindow between(GpsFix p1, GpsFix p2, StpParameters p) {
        double dt = p1.secondsTo(p2);
        if (!(dt > 0)) {
            throw new IllegalArgumentException("fixes " + p1.index() + " and " + p2.index()
                    + " are not in time order (dt = " + dt + " s)");
        }
        LocalFrame frame = LocalFrame.at((p1.latDeg() + p2.latDeg()) / 2, Longitude.midpoint(p1.lonDeg(), p2.lonDeg()));
        double x1 = frame.x(p1.lonDeg());
        double y1 = frame.y(p1.latDeg());
        double x2 = frame.x(p2.lonDeg());
        double y2 = frame.y(p2.latDeg());
        double dx = x2 - x1;
        double dy = y2 - y1;
        double c = Planar.length(dx, dy) / 2;
        double v = p1.speedMps();
        if (!(v >= 0)) {
            v = 2 * c / dt;
        }
        double semiMajor = Math.min(Math.max(v * dt, p.minDistanceM()), p.maxAxisM());
        if (semiMajor <= c) {
            semiMajor = c + p.minDistanceM();
        }
        double semiMinor = Math.max(Math.sqrt(semiMajor * semiMajor - c * c), p.minAxisM());
        double theta = Math.atan2(dy, dx);
        double cos = Math.cos(theta);
        double sin = Math.sin(theta);
        double ax = Math.sqrt(semiMajor * semiMajor * cos * cos + semiMinor * semiMinor * sin * sin);
        double ay = Math.sqrt(semiMajor * semiMajor * sin * sin + semiMinor * semiMinor * cos * cos);
        return new StpWindow(frame, semiMajor, c, semiMinor, theta,
                Math.max(ax, p.minAxisM()), Math.max(ay, p.minAxisM()), v, 0);
    }

    /** The window doubled about its centre: each half-side times 2 (spec section 5). */
    public StpWindow doubled() {
        return new StpWindow(frame, semiMajorM, halfFocalM, semiMinorM, thetaRad, 2 * halfWidthM, 2 * halfHeightM,
                speedMps, growths + 1);
    }

    /** Whether a point of the frame lies in the window, border included. */
    public boolean contains(double xM, double yM) {
        return Math.abs(xM) <= halfWidthM && Math.abs(yM) <= halfHeightM;
    }

    /** The window's west edge, in [-180, 180) [deg]: above {@link #maxLonDeg()} where the window crosses the antimeridian. */
    public double minLonDeg() {
        return frame.lon(-halfWidthM);
    }

    /** The window's east edge, in [-180, 180) [deg]. */
    public double maxLonDeg() {
        return frame.lon(halfWidthM);
    }

    public double minLatDeg() {
        return frame.lat(-halfHeightM);
    }

    public double maxLatDeg() {
        return frame.lat(halfHeightM);
    }
}
