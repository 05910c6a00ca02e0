package io.github.stpiwc;

import java.awt.image.BufferedImage;

/** What the browser tests read of a screenshot: colours blended as a page draws them, and pixels of a colour. */
public final class Pixels {

    private Pixels() {
    }

    /** {@code colour} drawn at opacity {@code alpha} over {@code under}, as RGB. */
    public static int blend(int colour, int under, double alpha) {
        int out = 0;
        for (int shift = 16; shift >= 0; shift -= 8) {
            double c = ((colour >> shift) & 0xff) * alpha + ((under >> shift) & 0xff) * (1 - alpha);
            out = (out << 8) | (int) Math.round(c);
        }
        return out;
    }

    /** Pixels within {@code tolerance} of {@code rgb} in every channel. */
    public static int count(BufferedImage img, int rgb, int tolerance) {
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int p = img.getRGB(x, y);
                if (Math.abs(((p >> 16) & 0xff) - ((rgb >> 16) & 0xff)) <= tolerance
                        && Math.abs(((p >> 8) & 0xff) - ((rgb >> 8) & 0xff)) <= tolerance
                        && Math.abs((p & 0xff) - (rgb & 0xff)) <= tolerance) {
                    n++;
                }
            }
        }
        return n;
    }
}
