package io.github.stpiwc.network;

/** Which directions of a road segment may be driven (spec section 2). */
public enum Oneway {
    /** Both directions. */
    NO,
    /** Only in way order ({@code oneway=yes}, {@code junction=roundabout}, {@code highway=motorway}). */
    FORWARD,
    /** Only against way order ({@code oneway=-1}). */
    BACKWARD
}
