package org.facefit.paint;

import boofcv.struct.image.GrayF32;

/**
 * The per-pixel feature vector of Hertzmann et al. 2001, §3.1: the luminance of the unfiltered image in a full
 * {@code fine × fine} neighbourhood and of the filtered image in the causal half of it (the pixels before the
 * centre in scan order, already synthesised), plus — below the coarsest level — full {@code coarse × coarse}
 * neighbourhoods of both images one level coarser. Each entry is weighted by the square root of a Gaussian of its
 * distance from the centre (σ = half the neighbourhood side), so squared Euclidean distances are Gaussian-weighted
 * sums of squared differences. Coordinates outside the image are clamped to the border.
 */
final class Features {
    private final int[] fineDx;
    private final int[] fineDy;
    private final float[] fineW;
    private final int causal;
    private final int[] coarseDx;
    private final int[] coarseDy;
    private final float[] coarseW;
    private final boolean withCoarse;

    Features(int fine, int coarse, boolean withCoarse) {
        int n = fine * fine;
        fineDx = new int[n];
        fineDy = new int[n];
        fineW = new float[n];
        fill(fine, fineDx, fineDy, fineW);
        causal = n / 2;
        int m = coarse * coarse;
        coarseDx = new int[m];
        coarseDy = new int[m];
        coarseW = new float[m];
        fill(coarse, coarseDx, coarseDy, coarseW);
        this.withCoarse = withCoarse;
    }

    private static void fill(int side, int[] dx, int[] dy, float[] w) {
        int h = side / 2;
        double sigma = Math.max(0.5, h);
        int i = 0;
        for (int y = -h; y <= h; y++) {
            for (int x = -h; x <= h; x++, i++) {
                dx[i] = x;
                dy[i] = y;
                w[i] = (float) Math.sqrt(Math.exp(-(x * x + y * y) / (2 * sigma * sigma)));
            }
        }
    }

    int length() {
        return fineDx.length + causal + (withCoarse ? 2 * coarseDx.length : 0);
    }

    /** Offsets (dx, dy) of the causal neighbours, in scan order: pixels synthesised before the centre. */
    int causalCount() {
        return causal;
    }

    int causalDx(int i) {
        return fineDx[i];
    }

    int causalDy(int i) {
        return fineDy[i];
    }

    /**
     * Writes the feature vector of pixel (x, y) into {@code out}: {@code src}/{@code filtered} at this level,
     * {@code srcCoarse}/{@code filteredCoarse} one level coarser (ignored without the coarse part).
     */
    void extract(GrayF32 src, GrayF32 filtered, GrayF32 srcCoarse, GrayF32 filteredCoarse, int x, int y, float[] out) {
        int k = 0;
        int w = src.width;
        int h = src.height;
        for (int i = 0; i < fineDx.length; i++) {
            out[k++] = fineW[i] * src.data[clamp(y + fineDy[i], h) * w + clamp(x + fineDx[i], w)];
        }
        for (int i = 0; i < causal; i++) {
            out[k++] = fineW[i] * filtered.data[clamp(y + fineDy[i], h) * w + clamp(x + fineDx[i], w)];
        }
        if (!withCoarse) return;
        int cx = x / 2;
        int cy = y / 2;
        int cw = srcCoarse.width;
        int ch = srcCoarse.height;
        for (int i = 0; i < coarseDx.length; i++) {
            int idx = clamp(cy + coarseDy[i], ch) * cw + clamp(cx + coarseDx[i], cw);
            out[k++] = coarseW[i] * srcCoarse.data[idx];
            out[k++] = coarseW[i] * filteredCoarse.data[idx];
        }
    }

    private static int clamp(int v, int n) {
        return v < 0 ? 0 : (v >= n ? n - 1 : v);
    }
}
