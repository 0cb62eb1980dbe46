package org.facefit.paint;

import boofcv.alg.filter.blur.BlurImageOps;
import boofcv.struct.image.GrayF32;
import boofcv.struct.image.InterleavedU8;

/**
 * The drawing surface of a structural portrait (the analogy's A and B, crafting paper §4, Fig. 3): a grey shading
 * estimate, blurred, with the face's contour curves drawn over it as dark anti-aliased strokes. Photo and texture
 * portraits are drawn by the same rules at the same scale (pixels per eye distance), so their structures compare.
 */
final class PortraitCanvas {
    /** Grey of the strokes. */
    static final float INK = 20;
    /** Stroke width, as a fraction of the outer-eye distance. */
    static final double STROKE = 0.018;
    /** Blur of the shading estimate, σ as a fraction of the outer-eye distance. */
    static final double SHADING_BLUR = 0.06;

    private final GrayF32 grey;

    PortraitCanvas(GrayF32 shading, double eyeDistance) {
        double sigma = Math.max(0.5, SHADING_BLUR * eyeDistance);
        grey = BlurImageOps.gaussian(shading, null, sigma, (int) Math.ceil(3 * sigma), null);
    }

    /** Draws a polyline of points (x, y interleaved, pixels); segments longer than {@code maxSegment} are skipped. */
    void stroke(double[] xy, boolean closed, double width, double maxSegment) {
        int n = xy.length / 2;
        int segs = closed ? n : n - 1;
        for (int k = 0; k < segs; k++) {
            int j = (k + 1) % n;
            double ax = xy[2 * k], ay = xy[2 * k + 1], bx = xy[2 * j], by = xy[2 * j + 1];
            if (!Double.isFinite(ax + ay + bx + by) || Math.hypot(bx - ax, by - ay) > maxSegment) continue;
            segment(ax, ay, bx, by, width / 2);
        }
    }

    private void segment(double ax, double ay, double bx, double by, double half) {
        int x0 = Math.max(0, (int) Math.floor(Math.min(ax, bx) - half - 1));
        int x1 = Math.min(grey.width - 1, (int) Math.ceil(Math.max(ax, bx) + half + 1));
        int y0 = Math.max(0, (int) Math.floor(Math.min(ay, by) - half - 1));
        int y1 = Math.min(grey.height - 1, (int) Math.ceil(Math.max(ay, by) + half + 1));
        double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
        for (int y = y0; y <= y1; y++) {
            for (int x = x0; x <= x1; x++) {
                double px = x + 0.5 - ax, py = y + 0.5 - ay;
                double t = len2 > 0 ? Math.max(0, Math.min(1, (px * dx + py * dy) / len2)) : 0;
                double d = Math.hypot(px - t * dx, py - t * dy);
                double alpha = Math.max(0, Math.min(1, half + 0.5 - d));
                if (alpha <= 0) continue;
                int i = grey.startIndex + y * grey.stride + x;
                float g = grey.data[i];
                grey.data[i] = (float) Math.min(g, g * (1 - alpha) + INK * alpha);
            }
        }
    }

    /** The portrait as an opaque grey RGBA image. */
    InterleavedU8 image() {
        InterleavedU8 out = new InterleavedU8(grey.width, grey.height, 4);
        for (int y = 0; y < grey.height; y++) {
            for (int x = 0; x < grey.width; x++) {
                int g = ColourPlanes.clamp(grey.get(x, y));
                int o = out.startIndex + y * out.stride + 4 * x;
                out.data[o] = (byte) g;
                out.data[o + 1] = (byte) g;
                out.data[o + 2] = (byte) g;
                out.data[o + 3] = (byte) 0xFF;
            }
        }
        return out;
    }
}
