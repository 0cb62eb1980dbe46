package org.facefit.landmarks;

import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Draw;
import org.facefit.image.Rgba;

/**
 * Copies of a photo that the landmark tests make (never committed): rotated, mirrored, cropped,
 * rescaled, composed. Each has the map of a photo point into the copy, so expected points follow.
 */
final class ImageVariants {
    /** A copy and how a point (x, y) of the original moves into it. */
    record Variant(String name, InterleavedU8 image, double[] m) {
        /** m = [a, b, c, d, e, f]: x' = a·x + b·y + c, y' = d·x + e·y + f. */
        double[] apply(double x, double y) { return new double[] {m[0] * x + m[1] * y + m[2], m[3] * x + m[4] * y + m[5]}; }
        /** The copy's scale relative to the original. */
        double scale() { return Math.hypot(m[0], m[3]); }
    }

    private ImageVariants() {
    }

    /** Rotated by {@code degrees} (clockwise on screen) about the centre, on a canvas that keeps every pixel. */
    static Variant rotated(InterleavedU8 src, double degrees) {
        double a = Math.toRadians(degrees), c = Math.cos(a), s = Math.sin(a);
        int w = (int) Math.ceil(Math.abs(src.width * c) + Math.abs(src.height * s));
        int h = (int) Math.ceil(Math.abs(src.width * s) + Math.abs(src.height * c));
        double cx = src.width / 2.0, cy = src.height / 2.0, ox = w / 2.0, oy = h / 2.0;
        // forward: x' = c(x − cx) − s(y − cy) + ox
        double[] m = {c, -s, ox - c * cx + s * cy, s, c, oy - s * cx - c * cy};
        return warp("rotated " + degrees, src, w, h, m);
    }

    /** Scaled by {@code factor}. */
    static Variant rescaled(InterleavedU8 src, double factor) {
        int w = (int) Math.round(src.width * factor), h = (int) Math.round(src.height * factor);
        return warp("rescaled " + factor, src, w, h, new double[] {factor, 0, 0, 0, factor, 0});
    }

    /** Mirrored left–right. */
    static Variant mirrored(InterleavedU8 src) {
        return warp("mirrored", src, src.width, src.height, new double[] {-1, 0, src.width, 0, 1, 0});
    }

    /** The window [x0, x0 + w) × [y0, y0 + h). */
    static Variant cropped(InterleavedU8 src, int x0, int y0, int w, int h) {
        InterleavedU8 out = Rgba.create(w, h);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) Rgba.set(out, x, y, Rgba.get(src, x + x0, y + y0));
        return new Variant("cropped", out, new double[] {1, 0, -x0, 0, 1, -y0});
    }

    /** {@code a} at the origin and {@code b} (scaled by {@code scaleB}) to its right, on a grey canvas. */
    static InterleavedU8 sideBySide(InterleavedU8 a, InterleavedU8 b, double scaleB) {
        InterleavedU8 small = rescaled(b, scaleB).image();
        InterleavedU8 out = Rgba.create(a.width + small.width, Math.max(a.height, small.height));
        Draw.fillRect(out, 0, 0, out.width, out.height, 0x808080);
        Draw.paste(out, a, 0, 0);
        Draw.paste(out, small, a.width, 0);
        return out;
    }

    /** Resamples through the inverse of the affine map m (bilinear); outside the source: mid grey. */
    private static Variant warp(String name, InterleavedU8 src, int w, int h, double[] m) {
        double det = m[0] * m[4] - m[1] * m[3];
        double ia = m[4] / det, ib = -m[1] / det, id = -m[3] / det, ie = m[0] / det;
        InterleavedU8 out = Rgba.create(w, h);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                double px = x + 0.5 - m[2], py = y + 0.5 - m[5];
                double sx = ia * px + ib * py, sy = id * px + ie * py;
                boolean in = sx >= 0 && sy >= 0 && sx <= src.width && sy <= src.height;
                Rgba.set(out, x, y, in ? Rgba.sample(src, sx - 0.5, sy - 0.5) : 0xFF808080);
            }
        }
        return new Variant(name, out, m);
    }
}
