package org.facefit.imaging;

import java.util.Arrays;

/**
 * An 8-bit-per-channel image held as packed ARGB ints, row-major, top row first: the core's image
 * type (no AWT), used for texture photos and rendered views.
 *
 * <p>Coordinates: pixel (x, y) is column x, row y from the top. For sampling at sub-pixel positions
 * the centre of pixel (x, y) lies at the continuous point (x, y); {@link #sampleUv} maps OBJ texture
 * coordinates (u right, v up, the unit square covering the whole image) onto that grid.
 */
public final class RgbImage {
    private final int width;
    private final int height;
    private final int[] argb;

    /** A new image, all pixels opaque black. */
    public RgbImage(int width, int height) {
        this(width, height, filled(width, height, 0xFF000000));
    }

    /** Wraps {@code argb} (#width × #height, row-major, top first); the array is taken, not copied. */
    public RgbImage(int width, int height, int[] argb) {
        if (width <= 0 || height <= 0) throw new IllegalArgumentException("image size " + width + "x" + height);
        if ((long) width * height != argb.length) {
            throw new IllegalArgumentException("pixel array length " + argb.length + " != " + width + "x" + height);
        }
        this.width = width;
        this.height = height;
        this.argb = argb;
    }

    private static int[] filled(int w, int h, int value) {
        if (w <= 0 || h <= 0) throw new IllegalArgumentException("image size " + w + "x" + h);
        int[] a = new int[Math.multiplyExact(w, h)];
        Arrays.fill(a, value);
        return a;
    }

    public int width() { return width; }
    public int height() { return height; }
    /** The live pixel array (ARGB, row-major, top row first). */
    public int[] argb() { return argb; }

    /** Packed ARGB of pixel (x, y). */
    public int get(int x, int y) {
        check(x, y);
        return argb[y * width + x];
    }

    public void set(int x, int y, int value) {
        check(x, y);
        argb[y * width + x] = value;
    }

    /** Sets an opaque pixel from 0–255 channels (values are clamped). */
    public void setRgb(int x, int y, int r, int g, int b) {
        set(x, y, pack(255, r, g, b));
    }

    private void check(int x, int y) {
        if (x < 0 || y < 0 || x >= width || y >= height) {
            throw new IndexOutOfBoundsException("pixel (" + x + ", " + y + ") outside " + width + "x" + height);
        }
    }

    /** True if every pixel has alpha 255. */
    public boolean isOpaque() {
        for (int p : argb) if ((p >>> 24) != 0xFF) return false;
        return true;
    }

    /**
     * Bilinear sample at the continuous position (x, y), pixel centres at integer coordinates;
     * positions outside the image are clamped to the border. Returns packed ARGB (rounded).
     */
    public int sample(double x, double y) {
        double[] c = sample(x, y, new double[4]);
        return pack((int) Math.round(c[3]), (int) Math.round(c[0]), (int) Math.round(c[1]), (int) Math.round(c[2]));
    }

    /**
     * Bilinear sample at (x, y) into {@code dest} as r, g, b, a in 0–255 (unrounded); returns dest.
     * NaN positions give the top-left pixel (clamped) rather than garbage.
     */
    public double[] sample(double x, double y, double[] dest) {
        double cx = clamp(x, width - 1), cy = clamp(y, height - 1);
        int x0 = (int) Math.floor(cx), y0 = (int) Math.floor(cy);
        int x1 = Math.min(x0 + 1, width - 1), y1 = Math.min(y0 + 1, height - 1);
        double fx = cx - x0, fy = cy - y0;
        int p00 = argb[y0 * width + x0], p10 = argb[y0 * width + x1];
        int p01 = argb[y1 * width + x0], p11 = argb[y1 * width + x1];
        for (int ch = 0; ch < 4; ch++) {
            int shift = ch == 3 ? 24 : 16 - 8 * ch;
            double top = ((p00 >>> shift) & 0xFF) * (1 - fx) + ((p10 >>> shift) & 0xFF) * fx;
            double bottom = ((p01 >>> shift) & 0xFF) * (1 - fx) + ((p11 >>> shift) & 0xFF) * fx;
            dest[ch] = top * (1 - fy) + bottom * fy;
        }
        return dest;
    }

    /** Bilinear sample at texture coordinates (u right, v up; (0,0) = bottom-left corner of the image). */
    public int sampleUv(double u, double v) {
        return sample(u * width - 0.5, (1 - v) * height - 0.5);
    }

    private static double clamp(double v, int max) {
        if (!(v > 0)) return 0; // also NaN
        return Math.min(v, max);
    }

    /** Packs 0–255 channels (clamped) into ARGB. */
    public static int pack(int a, int r, int g, int b) {
        return (clamp8(a) << 24) | (clamp8(r) << 16) | (clamp8(g) << 8) | clamp8(b);
    }

    private static int clamp8(int v) {
        return v < 0 ? 0 : Math.min(v, 255);
    }

    public RgbImage copy() {
        return new RgbImage(width, height, argb.clone());
    }

    @Override
    public String toString() {
        return "RgbImage[" + width + "x" + height + "]";
    }
}
