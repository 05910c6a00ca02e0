package io.github.stpiwc.iwc;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.geo.Planar;
import io.github.stpiwc.trajectory.GpsFix;

/** The directions of travel of spec section 6, as angles {@code atan2(north, east)} [rad]. */
public final class Directions {

    /** Fixes closer than this give no direction: their bearing is GPS jitter [m]. */
    public static final double MIN_SEPARATION_M = 2.0;

    private Directions() {
    }

    /**
     * The bearing from fix a to fix b, or {@code NaN} when they are closer than
     * {@link #MIN_SEPARATION_M}: the heading h candidate of spec section 6 (eq. 2-11's
     * {@code arccot((y_{j+2} - y_{j+1}) / (x_{j+2} - x_{j+1}))}).
     */
    public static double bearingRad(GpsFix a, GpsFix b) {
        LocalFrame f = LocalFrame.at(a.latDeg(), a.lonDeg());
        double dx = f.x(b.lonDeg());
        double dy = f.y(b.latDeg());
        return Planar.length(dx, dy) < MIN_SEPARATION_M ? Double.NaN : Math.atan2(dy, dx);
    }

    /**
     * The fitted direction f of spec section 6: the principal axis of the least-squares line
     * through three fixes (so that a north-south drive works), oriented from the first towards the
     * third, or along h when those are closer than 2 m; h itself when all three lie within 2 m.
     * Coordinates are in one local frame [m]; {@code NaN} when it cannot be oriented (h undefined).
     */
    public static double fittedRad(double x0, double y0, double x1, double y1, double x2, double y2, double hRad) {
        double d02 = Planar.length(x2 - x0, y2 - y0);
        if (d02 < MIN_SEPARATION_M && Planar.length(x1 - x0, y1 - y0) < MIN_SEPARATION_M
                && Planar.length(x2 - x1, y2 - y1) < MIN_SEPARATION_M) {
            return hRad;
        }
        double mx = (x0 + x1 + x2) / 3;
        double my = (y0 + y1 + y2) / 3;
        double sxx = sq(x0 - mx) + sq(x1 - mx) + sq(x2 - mx);
        double syy = sq(y0 - my) + sq(y1 - my) + sq(y2 - my);
        double sxy = (x0 - mx) * (y0 - my) + (x1 - mx) * (y1 - my) + (x2 - mx) * (y2 - my);
        double axis = 0.5 * Math.atan2(2 * sxy, sxx - syy);
        double ux = Math.cos(axis);
        double uy = Math.sin(axis);
        double towardsX;
        double towardsY;
        if (d02 >= MIN_SEPARATION_M) {
            towardsX = x2 - x0;
            towardsY = y2 - y0;
        } else if (!Double.isNaN(hRad)) {
            towardsX = Math.cos(hRad);
            towardsY = Math.sin(hRad);
        } else {
            return Double.NaN;
        }
        return ux * towardsX + uy * towardsY >= 0 ? axis : axis + Math.PI;
    }

    private static double sq(double v) {
        return v * v;
    }
}
