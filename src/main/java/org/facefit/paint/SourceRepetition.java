package org.facefit.paint;

import boofcv.struct.image.GrayU8;

/**
 * How unevenly an analogy's output draws on its example: the texels copied from the most used small window of A′,
 * relative to the share that window would get if every source pixel were used equally often. Repeated patches — the
 * same few example pixels tiled over a large target — make one window's share many times its fair one; a synthesis
 * that spreads its copies over the example stays near 1 (uniformly random copies, 20 per source pixel, give 1.16 on
 * 5 × 5 windows). The measure reads only the source map, so it does not depend on the image content.
 *
 * @param overuse       the largest (texels copied from a window ÷ its source pixels) ÷ (texels ÷ source pixels)
 *                      over all windows lying at least half in the source mask
 * @param largestShare  the largest fraction of the texels copied from any one window
 * @param window        the window side in example pixels
 */
public record SourceRepetition(double overuse, double largestShare, int window) {
    /** Window side used by the painting's checks: small against a component, large against a pixel. */
    public static final int WINDOW = 5;

    /**
     * The repetition of a source map.
     *
     * @param source     per target pixel the index y·width + x of its example pixel, −1 where none
     * @param sourceMask the example pixels that may be copied (width × height of the example)
     */
    public static SourceRepetition of(int[] source, GrayU8 sourceMask, int window) {
        int w = sourceMask.width, h = sourceMask.height;
        long[] used = new long[(w + 1) * (h + 1)];
        long[] allowed = new long[(w + 1) * (h + 1)];
        int[] count = new int[w * h];
        long texels = 0;
        for (int s : source) {
            if (s < 0) continue;
            count[s]++;
            texels++;
        }
        long pixels = 0;
        for (int y = 0; y < h; y++) {
            long rowUsed = 0, rowAllowed = 0;
            for (int x = 0; x < w; x++) {
                rowUsed += count[y * w + x];
                boolean in = sourceMask.data[y * w + x] != 0;
                rowAllowed += in ? 1 : 0;
                pixels += in ? 1 : 0;
                used[(y + 1) * (w + 1) + x + 1] = used[y * (w + 1) + x + 1] + rowUsed;
                allowed[(y + 1) * (w + 1) + x + 1] = allowed[y * (w + 1) + x + 1] + rowAllowed;
            }
        }
        if (texels == 0 || pixels == 0) return new SourceRepetition(0, 0, window);
        double fair = texels / (double) pixels;
        double worst = 0, share = 0;
        int side = Math.min(window, Math.min(w, h));
        for (int y = 0; y + side <= h; y++) {
            for (int x = 0; x + side <= w; x++) {
                long u = box(used, w, x, y, side), a = box(allowed, w, x, y, side);
                if (2 * a < (long) side * side) continue;
                worst = Math.max(worst, u / (double) a / fair);
                share = Math.max(share, u / (double) texels);
            }
        }
        return new SourceRepetition(worst, share, side);
    }

    private static long box(long[] sum, int w, int x, int y, int side) {
        int s = w + 1;
        return sum[(y + side) * s + x + side] - sum[y * s + x + side] - sum[(y + side) * s + x] + sum[y * s + x];
    }
}
