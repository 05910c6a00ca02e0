package io.github.stpiwc.api;

import io.github.stpiwc.geo.Longitude;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.Trajectory;
import java.util.Locale;
import org.locationtech.jts.geom.Envelope;

/**
 * How much of a trip the map covers: the fixes outside the bounding box of the map's roads, and
 * whether the trip would fit the map with latitude and longitude swapped (the usual mistake with a
 * CSV whose columns are in the other order).
 *
 * @param fixes       the trip's fixes
 * @param outside     those outside the map's roads' bounding box
 * @param fitsSwapped whether most fixes are outside but nearly all would be inside with latitude
 *                    and longitude swapped
 * @param roads       the bounding box of the map's roads, x longitude and y latitude [deg]
 */
public record MapCoverage(int fixes, int outside, boolean fitsSwapped, Envelope roads) {

    /** A trip with more of its fixes than this outside the map is warned of [1]. */
    public static final double WARN_SHARE = 0.05;

    public MapCoverage {
        roads = new Envelope(roads);
    }

    /** The coverage of a trip by a network's roads. */
    public static MapCoverage of(Trajectory trip, RoadNetwork network) {
        Envelope box = network.extent();
        int outside = 0;
        int swappedInside = 0;
        for (GpsFix f : trip.fixes()) {
            if (!in(box, f.lonDeg(), f.latDeg())) {
                outside++;
            }
            if (in(box, f.latDeg(), f.lonDeg())) {
                swappedInside++;
            }
        }
        int n = trip.size();
        boolean swapped = n > 0 && outside > n * (1 - WARN_SHARE) && swappedInside >= n * (1 - WARN_SHARE);
        return new MapCoverage(n, outside, swapped, box);
    }

    /** Whether a point lies in a box of the roads, whose longitudes run past 180 on a map across the antimeridian. */
    private static boolean in(Envelope box, double lonDeg, double latDeg) {
        return !box.isNull() && latDeg >= box.getMinY() && latDeg <= box.getMaxY()
                && Longitude.within(lonDeg, box.getMinX(), box.getMaxX());
    }

    /** The share of the fixes outside the map's roads' bounding box, 0 without fixes [1]. */
    public double outsideShare() {
        return fixes == 0 ? 0 : (double) outside / fixes;
    }

    /**
     * One warning line when the map covers only part of the trip (more than {@value #WARN_SHARE}
     * of its fixes outside, but not all) or the trip fits it only with latitude and longitude
     * swapped; null otherwise. A trip wholly outside is the no-match warning's to say.
     */
    public String warning() {
        if (fitsSwapped) {
            return "the trip fits the map with latitude and longitude swapped (name the columns: --lat-column, "
                    + "--lon-column)";
        }
        if (outsideShare() > WARN_SHARE && outside < fixes) {
            return String.format(Locale.ROOT, "%d of %d fixes (%.0f %%) lie outside the map's roads (lat %.4f..%.4f, "
                    + "lon %.4f..%.4f): the map covers only part of the trip", outside, fixes, 100 * outsideShare(),
                    roads.getMinY(), roads.getMaxY(), roads.getMinX(), roads.getMaxX());
        }
        return null;
    }
}
