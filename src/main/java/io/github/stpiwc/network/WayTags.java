package io.github.stpiwc.network;

/**
 * The tags a segment takes from its way, held once for every way that has the same ones (a map
 * has a few thousand combinations for millions of segments).
 *
 * @param highway the way's {@code highway} value
 * @param name    the way's {@code name}, or an empty string
 * @param oneway  which directions may be driven
 */
record WayTags(String highway, String name, Oneway oneway) {
}
