package org.facefit.texture;

import boofcv.alg.filter.misc.AverageDownSampleOps;
import boofcv.alg.interpolate.InterpolatePixelS;
import boofcv.alg.misc.PixelMath;
import boofcv.factory.interpolate.FactoryInterpolation;
import boofcv.struct.border.BorderType;
import boofcv.struct.image.GrayF32;

/**
 * Fills pixels of an image smoothly from known pixels: a pull–push pyramid (Gortler, Grzeszczuk,
 * Szeliski, Cohen, "The Lumigraph", SIGGRAPH 1996, §3.2.2 — weighted 2×2 averages up to one pixel,
 * then each coarser level bilinearly interpolated into the holes of the finer one) gives every hole
 * pixel a first value, then Gauss–Seidel sweeps of the discrete Laplace equation over the hole pixels
 * (each the mean of its 4-neighbours that are known or holes) smooth the pyramid's blocks into a
 * membrane (harmonic) interpolant of the hole's border. The pyramid's levels are BoofCV {@link GrayF32}
 * planes, down-sampled and interpolated by BoofCV.
 *
 * <p>Calling order: 1. mark {@code known} and {@code hole} pixels (disjoint; pixels in neither are
 * ignored: they are no source and stay as they are), 2. {@link #fill}. Known pixels are never written.
 */
public final class MembraneFill {
    /** Gauss–Seidel sweeps after the pyramid (enough to smooth a 2^k block for the hole sizes of a face photo). */
    public static final int DEFAULT_SWEEPS = 60;

    private MembraneFill() {
    }

    /**
     * Writes a smooth fill into the {@code hole} pixels of {@code argb} (W·H packed ARGB, row-major,
     * top first; alpha written opaque) from the {@code known} pixels. Returns the number of pixels
     * filled (0 when there is no known pixel).
     */
    public static int fill(int[] argb, int width, int height, boolean[] known, boolean[] hole, int sweeps) {
        int n = width * height;
        if (argb.length != n || known.length != n || hole.length != n) throw new IllegalArgumentException("arrays must be "
                + width + "x" + height);
        if (sweeps < 0) throw new IllegalArgumentException("sweeps " + sweeps + " < 0");
        int holes = 0, knowns = 0;
        for (int i = 0; i < n; i++) {
            if (hole[i] && known[i]) throw new IllegalArgumentException("pixel " + (i % width) + "," + (i / width)
                    + " is both known and a hole");
            if (hole[i]) holes++;
            if (known[i]) knowns++;
        }
        if (holes == 0 || knowns == 0) return 0;
        // work in the bounding box of the known and hole pixels (the rest is ignored anyway)
        int x0 = width, y0 = height, x1 = -1, y1 = -1;
        for (int i = 0; i < n; i++) {
            if (!known[i] && !hole[i]) continue;
            int x = i % width, y = i / width;
            x0 = Math.min(x0, x); x1 = Math.max(x1, x);
            y0 = Math.min(y0, y); y1 = Math.max(y1, y);
        }
        int bw = x1 - x0 + 1, bh = y1 - y0 + 1, bn = bw * bh;
        GrayF32[] col = {new GrayF32(bw, bh), new GrayF32(bw, bh), new GrayF32(bw, bh)};
        GrayF32 w = new GrayF32(bw, bh);
        boolean[] bk = new boolean[bn], bhole = new boolean[bn];
        for (int y = 0; y < bh; y++) {
            for (int x = 0; x < bw; x++) {
                int i = (y + y0) * width + x + x0, j = y * bw + x;
                bk[j] = known[i];
                bhole[j] = hole[i];
                if (!known[i]) continue;
                int p = argb[i];
                col[0].data[j] = (p >>> 16) & 0xFF;
                col[1].data[j] = (p >>> 8) & 0xFF;
                col[2].data[j] = p & 0xFF;
                w.data[j] = 1;
            }
        }
        pullPush(col, w, bhole);
        relax(new float[][] {col[0].data, col[1].data, col[2].data}, bw, bh, bk, bhole, sweeps);
        for (int y = 0; y < bh; y++) {
            for (int x = 0; x < bw; x++) {
                int j = y * bw + x;
                if (!bhole[j]) continue;
                argb[(y + y0) * width + x + x0] =
                        0xFF000000 | (to8(col[0].data[j]) << 16) | (to8(col[1].data[j]) << 8) | to8(col[2].data[j]);
            }
        }
        return holes;
    }

    private static int to8(float v) {
        int r = Math.round(v);
        return r < 0 ? 0 : Math.min(r, 255);
    }

    /**
     * One level of the pyramid: colours (not premultiplied) and weights in [0, 1]. {@code only}, when
     * not null, limits the push at this level to those pixels (the holes at the finest level).
     *
     * <p>Pull: BoofCV's 2×2 box mean ({@link AverageDownSampleOps}) of the premultiplied colours divided
     * by that of the weights is the weighted mean Σwc/Σw (the block's pixel count cancels); the coarse
     * weight is min(1, Σw). Push: BoofCV's bilinear interpolation of the coarser level, clamped at the
     * border, at the finer pixel's centre.
     */
    private static void pullPush(GrayF32[] col, GrayF32 w, boolean[] only) {
        int width = w.width, height = w.height;
        if (width == 1 && height == 1) return;
        int cw = AverageDownSampleOps.downSampleSize(width, 2), ch = AverageDownSampleOps.downSampleSize(height, 2);
        GrayF32 cwt = new GrayF32(cw, ch);
        AverageDownSampleOps.down(w, 2, cwt);
        GrayF32 premultiplied = new GrayF32(width, height);
        GrayF32[] cc = new GrayF32[3];
        for (int c = 0; c < 3; c++) {
            PixelMath.multiply(col[c], w, premultiplied);
            cc[c] = new GrayF32(cw, ch);
            AverageDownSampleOps.down(premultiplied, 2, cc[c]);
            for (int j = 0; j < cw * ch; j++) if (cwt.data[j] != 0) cc[c].data[j] /= cwt.data[j];
        }
        for (int y = 0; y < ch; y++) {
            int rows = Math.min(2, height - 2 * y);
            for (int x = 0; x < cw; x++) {
                int j = y * cw + x;
                cwt.data[j] = Math.min(1f, cwt.data[j] * rows * Math.min(2, width - 2 * x));
            }
        }
        pullPush(cc, cwt, null);
        // push: blend the finer level's partial values with the coarser level, bilinearly up-sampled
        InterpolatePixelS<GrayF32> up = FactoryInterpolation.bilinearPixelS(GrayF32.class, BorderType.EXTENDED);
        for (int c = 0; c < 3; c++) {
            up.setImage(cc[c]);
            float[] fine = col[c].data;
            for (int y = 0; y < height; y++) {
                float sy = (float) Math.min(ch - 1, Math.max(0, (y + 0.5) / 2 - 0.5));
                for (int x = 0; x < width; x++) {
                    int i = y * width + x;
                    float wi = w.data[i];
                    if (wi >= 1 || (only != null && !only[i])) continue;
                    float sx = (float) Math.min(cw - 1, Math.max(0, (x + 0.5) / 2 - 0.5));
                    fine[i] = wi * fine[i] + (1 - wi) * up.get(sx, sy);
                }
            }
        }
        for (int i = 0; i < width * height; i++) if (only == null || only[i]) w.data[i] = Math.max(w.data[i], 1);
    }

    private static void relax(float[][] col, int width, int height, boolean[] known, boolean[] hole, int sweeps) {
        int n = width * height;
        int count = 0;
        for (boolean h : hole) if (h) count++;
        int[] ids = new int[count];
        for (int i = 0, k = 0; i < n; i++) if (hole[i]) ids[k++] = i;
        for (int s = 0; s < sweeps; s++) {
            for (int i : ids) {
                int x = i % width, y = i / width;
                float r = 0, g = 0, b = 0;
                int m = 0;
                if (x > 0 && (known[i - 1] || hole[i - 1])) { r += col[0][i - 1]; g += col[1][i - 1]; b += col[2][i - 1]; m++; }
                if (x + 1 < width && (known[i + 1] || hole[i + 1])) { r += col[0][i + 1]; g += col[1][i + 1]; b += col[2][i + 1]; m++; }
                if (y > 0 && (known[i - width] || hole[i - width])) {
                    r += col[0][i - width]; g += col[1][i - width]; b += col[2][i - width]; m++;
                }
                if (y + 1 < height && (known[i + width] || hole[i + width])) {
                    r += col[0][i + width]; g += col[1][i + width]; b += col[2][i + width]; m++;
                }
                if (m == 0) continue;
                col[0][i] = r / m;
                col[1][i] = g / m;
                col[2][i] = b / m;
            }
        }
    }
}
