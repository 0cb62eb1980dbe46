package org.facefit.paint.job;

import boofcv.alg.filter.blur.BlurImageOps;
import boofcv.struct.image.GrayF32;
import boofcv.struct.image.InterleavedU8;
import org.facefit.landmarks.FaceLandmarks;
import org.facefit.paint.ColourPlanes;

/**
 * The example side of the analogy: A′ is the photo cut to a square around its face landmarks and resampled to the
 * portrait size; A is its luminance, smoothed (Gaussian, σ = {@value #SIGMA} px), as grey — a shading estimate
 * standing in for the structural portrait of the paper's §4.
 */
final class LuminancePortrait {
    /** Smoothing of A's luminance, in portrait pixels. */
    static final double SIGMA = 1.5;
    /** Half the square's side over half the landmarks' larger extent. */
    static final double FRAME = 1.15;

    final InterleavedU8 a, aPrime;
    /** Photo x = x0 + scale · portrait x, likewise y. */
    final double x0, y0, scale;

    LuminancePortrait(InterleavedU8 photo, FaceLandmarks lm, int size) {
        double minX = Double.MAX_VALUE, minY = Double.MAX_VALUE, maxX = -Double.MAX_VALUE, maxY = -Double.MAX_VALUE;
        for (int i = 0; i < FaceLandmarks.MESH_POINTS; i++) {
            minX = Math.min(minX, lm.x(i));
            maxX = Math.max(maxX, lm.x(i));
            minY = Math.min(minY, lm.y(i));
            maxY = Math.max(maxY, lm.y(i));
        }
        double half = FRAME * 0.5 * Math.max(maxX - minX, maxY - minY);
        x0 = 0.5 * (minX + maxX) - half;
        y0 = 0.5 * (minY + maxY) - half;
        scale = 2 * half / size;
        aPrime = new InterleavedU8(size, size, 4);
        for (int y = 0; y < size; y++) {
            for (int x = 0; x < size; x++) {
                int o = y * aPrime.stride + 4 * x;
                sample(photo, x0 + (x + 0.5) * scale - 0.5, y0 + (y + 0.5) * scale - 0.5, aPrime.data, o);
                aPrime.data[o + 3] = (byte) 255;
            }
        }
        GrayF32 lum = ColourPlanes.luminance(ColourPlanes.rgb(aPrime));
        GrayF32 smooth = BlurImageOps.gaussian(lum, null, SIGMA, (int) Math.ceil(3 * SIGMA), null);
        a = grey(smooth);
    }

    /** Landmark {@code i} in portrait pixels (x, y). */
    double[] point(FaceLandmarks lm, int i) {
        return new double[] {(lm.x(i) - x0) / scale, (lm.y(i) - y0) / scale};
    }

    /** Bilinear RGB at a continuous pixel position, the border clamped. */
    static void sample(InterleavedU8 img, double x, double y, byte[] out, int o) {
        int w = img.width, h = img.height;
        double cx = Math.max(0, Math.min(w - 1, x)), cy = Math.max(0, Math.min(h - 1, y));
        int x1 = (int) Math.floor(cx), y1 = (int) Math.floor(cy);
        int x2 = Math.min(w - 1, x1 + 1), y2 = Math.min(h - 1, y1 + 1);
        double fx = cx - x1, fy = cy - y1;
        int n = img.numBands;
        for (int c = 0; c < 3; c++) {
            int b = Math.min(c, n - 1);
            double v = (1 - fy) * ((1 - fx) * u(img, x1, y1, b, n) + fx * u(img, x2, y1, b, n))
                    + fy * ((1 - fx) * u(img, x1, y2, b, n) + fx * u(img, x2, y2, b, n));
            out[o + c] = (byte) Math.round(v);
        }
    }

    private static int u(InterleavedU8 img, int x, int y, int band, int bands) {
        return img.data[img.startIndex + y * img.stride + x * bands + band] & 0xFF;
    }

    /** A float plane as an opaque grey RGBA image. */
    static InterleavedU8 grey(GrayF32 g) {
        InterleavedU8 out = new InterleavedU8(g.width, g.height, 4);
        for (int y = 0; y < g.height; y++) {
            for (int x = 0; x < g.width; x++) {
                int v = Math.max(0, Math.min(255, Math.round(g.get(x, y))));
                int o = y * out.stride + 4 * x;
                out.data[o] = out.data[o + 1] = out.data[o + 2] = (byte) v;
                out.data[o + 3] = (byte) 255;
            }
        }
        return out;
    }
}
