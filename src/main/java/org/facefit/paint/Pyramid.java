package org.facefit.paint;

import boofcv.alg.filter.blur.BlurImageOps;
import boofcv.struct.image.GrayF32;
import boofcv.struct.image.GrayU8;

/**
 * Gaussian pyramids (Hertzmann et al. 2001, §3.1): level 0 is the image, each further level is the previous one
 * blurred by BoofCV's Gaussian (σ = {@link #SIGMA}) and subsampled by two (size ⌈n/2⌉). Masks go down by
 * "any of the 2×2 children".
 */
public final class Pyramid {
    /** Standard deviation of the blur before subsampling, in pixels of the finer level. */
    public static final double SIGMA = 1.0;
    private static final int RADIUS = 2;

    private Pyramid() {
    }

    /** {@code levels} levels of {@code img}, finest first. */
    public static GrayF32[] gaussian(GrayF32 img, int levels) {
        GrayF32[] out = new GrayF32[levels];
        out[0] = img;
        for (int l = 1; l < levels; l++) {
            GrayF32 prev = out[l - 1];
            GrayF32 blurred = BlurImageOps.gaussian(prev, null, SIGMA, RADIUS, null);
            GrayF32 next = new GrayF32((prev.width + 1) / 2, (prev.height + 1) / 2);
            for (int y = 0; y < next.height; y++) {
                for (int x = 0; x < next.width; x++) next.data[y * next.width + x] = blurred.get(2 * x, 2 * y);
            }
            out[l] = next;
        }
        return out;
    }

    /** {@code levels} levels of a 0/1 mask, finest first; a coarse pixel is set when any child is. */
    public static GrayU8[] mask(GrayU8 mask, int levels) {
        GrayU8[] out = new GrayU8[levels];
        out[0] = mask;
        for (int l = 1; l < levels; l++) {
            GrayU8 prev = out[l - 1];
            GrayU8 next = new GrayU8((prev.width + 1) / 2, (prev.height + 1) / 2);
            for (int y = 0; y < prev.height; y++) {
                for (int x = 0; x < prev.width; x++) {
                    if (prev.get(x, y) != 0) next.set(x / 2, y / 2, 1);
                }
            }
            out[l] = next;
        }
        return out;
    }

    /** Number of levels for images of these sizes so that the coarsest side stays at least {@code minSize}. */
    public static int levelsFor(int maxLevels, int minSize, int... sides) {
        int levels = 1;
        int smallest = Integer.MAX_VALUE;
        for (int s : sides) smallest = Math.min(smallest, s);
        while (levels < maxLevels && (smallest + 1) / 2 >= minSize) {
            smallest = (smallest + 1) / 2;
            levels++;
        }
        return levels;
    }
}
