package org.facefit.image;

import boofcv.struct.image.InterleavedU8;

/**
 * The core's colour image: a BoofCV {@link InterleavedU8} with four bands R, G, B, A (8 bits each,
 * row-major, top row first), and the few pixel operations FaceFit needs on it. Texture photos,
 * rendering textures, scans and rendered views are all such images; only {@code image.io} converts
 * them to and from files and AWT images.
 *
 * <p>Coordinates: pixel (x, y) is column x, row y from the top. For sampling at sub-pixel positions
 * the centre of pixel (x, y) lies at the continuous point (x, y); {@link #sampleUv} maps OBJ texture
 * coordinates (u right, v up, the unit square covering the whole image) onto that grid. Packed pixels
 * ({@code int}) are ARGB, alpha in the top byte.
 */
public final class Rgba {
    /** Bands per pixel: R, G, B, A. */
    public static final int BANDS = 4;

    private Rgba() {
    }

    /** A new image, all pixels opaque black. */
    public static InterleavedU8 create(int width, int height) {
        InterleavedU8 img = allocate(width, height);
        byte[] d = img.data;
        for (int i = 3; i < d.length; i += BANDS) d[i] = (byte) 0xFF;
        return img;
    }

    /** A new image from {@code argb} (#width × #height packed ARGB, row-major, top first). */
    public static InterleavedU8 fromArgb(int width, int height, int[] argb) {
        if ((long) width * height != argb.length) {
            throw new IllegalArgumentException("pixel array length " + argb.length + " != " + width + "x" + height);
        }
        InterleavedU8 img = allocate(width, height);
        setArgb(img, argb);
        return img;
    }

    private static InterleavedU8 allocate(int width, int height) {
        if (width <= 0 || height <= 0) throw new IllegalArgumentException("image size " + width + "x" + height);
        Math.multiplyExact(Math.multiplyExact(width, height), BANDS);
        return new InterleavedU8(width, height, BANDS);
    }

    /** Overwrites every pixel of {@code img} from {@code argb} (#width × #height packed ARGB). */
    public static void setArgb(InterleavedU8 img, int[] argb) {
        check(img);
        int w = img.width;
        if ((long) w * img.height != argb.length) throw new IllegalArgumentException("pixel array length " + argb.length);
        byte[] d = img.data;
        for (int y = 0, i = 0; y < img.height; y++) {
            int k = img.getIndex(0, y);
            for (int x = 0; x < w; x++, i++, k += BANDS) {
                int p = argb[i];
                d[k] = (byte) (p >>> 16);
                d[k + 1] = (byte) (p >>> 8);
                d[k + 2] = (byte) p;
                d[k + 3] = (byte) (p >>> 24);
            }
        }
    }

    /** The pixels of {@code img} as a new packed ARGB array (row-major, top first). */
    public static int[] toArgb(InterleavedU8 img) {
        check(img);
        int w = img.width;
        int[] out = new int[w * img.height];
        byte[] d = img.data;
        for (int y = 0, i = 0; y < img.height; y++) {
            int k = img.getIndex(0, y);
            for (int x = 0; x < w; x++, i++, k += BANDS) {
                out[i] = (d[k + 3] & 0xFF) << 24 | (d[k] & 0xFF) << 16 | (d[k + 1] & 0xFF) << 8 | (d[k + 2] & 0xFF);
            }
        }
        return out;
    }

    /** Packed ARGB of pixel (x, y). */
    public static int get(InterleavedU8 img, int x, int y) {
        checkPixel(img, x, y);
        int k = img.getIndex(x, y);
        byte[] d = img.data;
        return (d[k + 3] & 0xFF) << 24 | (d[k] & 0xFF) << 16 | (d[k + 1] & 0xFF) << 8 | (d[k + 2] & 0xFF);
    }

    /** Sets pixel (x, y) to the packed ARGB {@code value}. */
    public static void set(InterleavedU8 img, int x, int y, int value) {
        checkPixel(img, x, y);
        int k = img.getIndex(x, y);
        byte[] d = img.data;
        d[k] = (byte) (value >>> 16);
        d[k + 1] = (byte) (value >>> 8);
        d[k + 2] = (byte) value;
        d[k + 3] = (byte) (value >>> 24);
    }

    /** Sets an opaque pixel from 0–255 channels (values are clamped). */
    public static void setRgb(InterleavedU8 img, int x, int y, int r, int g, int b) {
        set(img, x, y, pack(255, r, g, b));
    }

    /** True if every pixel has alpha 255. */
    public static boolean isOpaque(InterleavedU8 img) {
        check(img);
        byte[] d = img.data;
        for (int y = 0; y < img.height; y++) {
            int k = img.getIndex(0, y);
            for (int x = 0; x < img.width; x++, k += BANDS) if (d[k + 3] != (byte) 0xFF) return false;
        }
        return true;
    }

    /**
     * Bilinear sample at the continuous position (x, y), pixel centres at integer coordinates;
     * positions outside the image are clamped to the border. Returns packed ARGB (rounded).
     */
    public static int sample(InterleavedU8 img, double x, double y) {
        double[] c = sample(img, x, y, new double[4]);
        return pack((int) Math.round(c[3]), (int) Math.round(c[0]), (int) Math.round(c[1]), (int) Math.round(c[2]));
    }

    /**
     * Bilinear sample at (x, y) into {@code dest} as r, g, b, a in 0–255 (unrounded); returns dest.
     * NaN positions give the top-left pixel (clamped) rather than garbage.
     */
    public static double[] sample(InterleavedU8 img, double x, double y, double[] dest) {
        int w = img.width, h = img.height;
        double cx = clamp(x, w - 1), cy = clamp(y, h - 1);
        int x0 = (int) Math.floor(cx), y0 = (int) Math.floor(cy);
        int x1 = Math.min(x0 + 1, w - 1), y1 = Math.min(y0 + 1, h - 1);
        double fx = cx - x0, fy = cy - y0;
        int k00 = img.getIndex(x0, y0), k10 = img.getIndex(x1, y0);
        int k01 = img.getIndex(x0, y1), k11 = img.getIndex(x1, y1);
        byte[] d = img.data;
        for (int ch = 0; ch < 4; ch++) {
            double top = (d[k00 + ch] & 0xFF) * (1 - fx) + (d[k10 + ch] & 0xFF) * fx;
            double bottom = (d[k01 + ch] & 0xFF) * (1 - fx) + (d[k11 + ch] & 0xFF) * fx;
            dest[ch] = top * (1 - fy) + bottom * fy;
        }
        return dest;
    }

    /** Bilinear sample at texture coordinates (u right, v up; (0,0) = bottom-left corner of the image). */
    public static int sampleUv(InterleavedU8 img, double u, double v) {
        return sample(img, u * img.width - 0.5, (1 - v) * img.height - 0.5);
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

    private static void check(InterleavedU8 img) {
        if (img.numBands != BANDS) throw new IllegalArgumentException("image has " + img.numBands + " bands, not " + BANDS + " (RGBA)");
    }

    private static void checkPixel(InterleavedU8 img, int x, int y) {
        if (x < 0 || y < 0 || x >= img.width || y >= img.height) {
            throw new IndexOutOfBoundsException("pixel (" + x + ", " + y + ") outside " + img.width + "x" + img.height);
        }
    }
}
