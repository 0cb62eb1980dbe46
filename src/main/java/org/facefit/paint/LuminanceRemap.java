package org.facefit.paint;

import boofcv.struct.image.GrayF32;
import boofcv.struct.image.GrayU8;

/**
 * Luminance remapping (Hertzmann et al. 2001, §3.4): Y ← (σ_B / σ_A)(Y − μ_A) + μ_B applied to A and A′, with the
 * means and standard deviations of A and B taken over their masks.
 */
public final class LuminanceRemap {
    /** Standard deviations below this (a flat image) leave the scale at 1. */
    public static final double FLAT_SD = 1e-3;

    private LuminanceRemap() {
    }

    /** Remaps every image in {@code targets} in place by the statistics of {@code a} (over aMask) and b. */
    public static void remap(GrayF32 a, GrayU8 aMask, GrayF32 b, GrayU8 bMask, GrayF32... targets) {
        double[] sa = stats(a, aMask);
        double[] sb = stats(b, bMask);
        double scale = sa[1] < FLAT_SD ? 1 : sb[1] / sa[1];
        for (GrayF32 t : targets) {
            for (int i = 0; i < t.data.length; i++) t.data[i] = (float) (scale * (t.data[i] - sa[0]) + sb[0]);
        }
    }

    /** Mean and standard deviation of {@code img} where {@code mask} is set. */
    static double[] stats(GrayF32 img, GrayU8 mask) {
        double sum = 0;
        double sum2 = 0;
        long n = 0;
        for (int i = 0; i < img.data.length; i++) {
            if (mask.data[i] == 0) continue;
            sum += img.data[i];
            sum2 += (double) img.data[i] * img.data[i];
            n++;
        }
        double mean = sum / n;
        return new double[] {mean, Math.sqrt(Math.max(0, sum2 / n - mean * mean))};
    }
}
