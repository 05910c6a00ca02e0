package io.github.stpiwc.geo;

/**
 * A local tangent plane about a reference point (spec section 1): {@code x = R·Δλ·cos φ0},
 * {@code y = R·Δφ}, in metres, x east and y north. All STP and IWC geometry of one matching step is
 * computed in a frame centred near the fixes of that step, so the metric error stays far below
 * 0.1 % on a map of any size (the thesis's equation 3-1 is not reproduced: it shrinks north-south
 * distances by sin φ). Longitudes are told apart the short way round ({@link Longitude}): a frame
 * near the antimeridian puts a point across it a few metres away, not 40,000 km.
 *
 * @param lat0Deg latitude of the origin [deg]
 * @param lon0Deg longitude of the origin [deg]
 * @param metresPerDegLon metres per degree of longitude at {@code lat0Deg}
 */
public record LocalFrame(double lat0Deg, double lon0Deg, double metresPerDegLon) {

    /** Mean Earth radius (IUGG) [m]. */
    public static final double EARTH_RADIUS_M = 6_371_008.8;

    /** Metres per degree of latitude [m/deg]. */
    public static final double METRES_PER_DEG_LAT = EARTH_RADIUS_M * Math.PI / 180.0;

    /** The frame whose origin is the given point. */
    public static LocalFrame at(double latDeg, double lonDeg) {
        return new LocalFrame(latDeg, lonDeg, METRES_PER_DEG_LAT * Math.cos(Math.toRadians(latDeg)));
    }

    /** Easting of a longitude in this frame, the short way round [m]. */
    public double x(double lonDeg) {
        return Longitude.wrap(lonDeg - lon0Deg) * metresPerDegLon;
    }

    /** Northing of a latitude in this frame [m]. */
    public double y(double latDeg) {
        return (latDeg - lat0Deg) * METRES_PER_DEG_LAT;
    }

    /** Longitude of an easting in this frame, in [-180, 180) [deg]. */
    public double lon(double xM) {
        return Longitude.normalize(lon0Deg + xM / metresPerDegLon);
    }

    /** Latitude of a northing in this frame [deg]. */
    public double lat(double yM) {
        return lat0Deg + yM / METRES_PER_DEG_LAT;
    }

    /** Distance between two geographic points, measured in a frame between them, the short way round [m]. */
    public static double distanceM(double lat1, double lon1, double lat2, double lon2) {
        double dy = (lat2 - lat1) * METRES_PER_DEG_LAT;
        double dx = Longitude.wrap(lon2 - lon1) * METRES_PER_DEG_LAT * Math.cos(Math.toRadians((lat1 + lat2) / 2));
        return Planar.length(dx, dy);
    }
}
