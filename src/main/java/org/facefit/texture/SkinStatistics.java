package org.facefit.texture;

import boofcv.alg.color.ColorYuv;
import boofcv.struct.image.InterleavedU8;
import org.ddogleg.sorting.QuickSelect;

/**
 * Robust colour statistics of a set of pixels (the face region's skin): per channel of YCbCr
 * (ITU-R BT.601, full range 0–255) the median and the scaled median absolute deviation
 * σ = 1.4826·MAD (equal to the standard deviation for normally distributed values), so a lip, an
 * eyebrow or a strand of hair inside the face does not move them.
 *
 * <p>The colour conversion is BoofCV's {@link ColorYuv} (Y = 0.299R + 0.587G + 0.114B,
 * U = 0.492(B − Y), V = 0.877(R − Y)), rescaled to full-range YCbCr, Cb = 128 + 0.5(B − Y)/(1 − 0.114),
 * Cr = 128 + 0.5(R − Y)/(1 − 0.299): the σ floor and the warmth's neutral point are defined in those
 * units. Medians are order statistics found by DDogleg's {@link QuickSelect} (linear time, exact).
 *
 * @param medianY  median luma
 * @param medianCb median blue-difference chroma
 * @param medianCr median red-difference chroma
 * @param sigmaY   robust spread of luma (at least {@link #MIN_SIGMA})
 * @param sigmaCb  robust spread of Cb (at least {@link #MIN_SIGMA})
 * @param sigmaCr  robust spread of Cr (at least {@link #MIN_SIGMA})
 * @param count    number of pixels measured
 */
public record SkinStatistics(double medianY, double medianCb, double medianCr,
                             double sigmaY, double sigmaCb, double sigmaCr, int count) {
    /** MAD to standard deviation for a normal distribution. */
    public static final double MAD_TO_SIGMA = 1.4826;
    /**
     * Floor of every σ (in 0–255 units): a flat synthetic region (MAD 0) would otherwise call every
     * other colour infinitely far; 2 units is below what an 8-bit photo's noise shows.
     */
    public static final double MIN_SIGMA = 2.0;

    /** Cb per unit of BoofCV's U: (0.5 / (1 − 0.114)) / 0.492. */
    private static final double CB_PER_U = 0.5 / (1 - 0.114) / 0.492;
    /** Cr per unit of BoofCV's V: (0.5 / (1 − 0.299)) / 0.877. */
    private static final double CR_PER_V = 0.5 / (1 - 0.299) / 0.877;

    /**
     * Statistics of the pixels of {@code photo} (RGBA, {@link org.facefit.image.Rgba}) whose
     * {@code mask} entry (W·H, row-major) is true; null if there are none.
     */
    public static SkinStatistics of(InterleavedU8 photo, boolean[] mask) {
        int w = photo.width;
        if (mask.length != w * photo.height) {
            throw new IllegalArgumentException("mask of " + mask.length + " for a " + w + "x" + photo.height + " image");
        }
        int n = 0;
        for (boolean b : mask) if (b) n++;
        if (n == 0) return null;
        double[] y = new double[n], cb = new double[n], cr = new double[n];
        double[] ycc = new double[3];
        byte[] d = photo.data;
        for (int i = 0, k = 0; i < mask.length; i++) {
            if (!mask[i]) continue;
            int at = photo.getIndex(i % w, i / w);
            ycbcr(d[at] & 0xFF, d[at + 1] & 0xFF, d[at + 2] & 0xFF, ycc);
            y[k] = ycc[0];
            cb[k] = ycc[1];
            cr[k++] = ycc[2];
        }
        double my = median(y), mcb = median(cb), mcr = median(cr);
        return new SkinStatistics(my, mcb, mcr, sigma(y, my), sigma(cb, mcb), sigma(cr, mcr), n);
    }

    /** Full-range BT.601 YCbCr of a packed ARGB pixel into {@code dest} (Y, Cb, Cr); returns dest. */
    public static double[] ycbcr(int argb, double[] dest) {
        return ycbcr((argb >>> 16) & 0xFF, (argb >>> 8) & 0xFF, argb & 0xFF, dest);
    }

    private static double[] ycbcr(int r, int g, int b, double[] dest) {
        ColorYuv.rgbToYuv(r, g, b, dest);
        dest[1] = 128 + CB_PER_U * dest[1];
        dest[2] = 128 + CR_PER_V * dest[2];
        return dest;
    }

    /** Robust chroma distance: √(zCb² + zCr²), z = (value − median)/σ. Independent of brightness. */
    public double chromaDistance(int argb) {
        double[] c = ycbcr(argb, new double[3]);
        double zb = (c[1] - medianCb) / sigmaCb, zr = (c[2] - medianCr) / sigmaCr;
        return Math.sqrt(zb * zb + zr * zr);
    }

    /**
     * Warmth of a pixel's chroma: its (Cb, Cr) offset from neutral grey projected onto the skin
     * median's offset, as a fraction of it — 1 for skin's hue and saturation, 0 for any grey (white,
     * black), negative for blue/green. Brown, blond and red hair lie near skin's hue: warm.
     */
    public double warmth(int argb) {
        double[] c = ycbcr(argb, new double[3]);
        double db = medianCb - 128, dr = medianCr - 128;
        double norm2 = db * db + dr * dr;
        if (norm2 < 1e-12) return 0;
        return ((c[1] - 128) * db + (c[2] - 128) * dr) / norm2;
    }

    /** Luma of a packed ARGB pixel (BT.601). */
    public static double luma(int argb) {
        return 0.299 * ((argb >>> 16) & 0xFF) + 0.587 * ((argb >>> 8) & 0xFF) + 0.114 * (argb & 0xFF);
    }

    /** Robust luma distance |Y − median|/σY. */
    public double lumaDistance(int argb) {
        double[] c = ycbcr(argb, new double[3]);
        return Math.abs(c[0] - medianY) / sigmaY;
    }

    /** The median of {@code a} (not changed). */
    private static double median(double[] a) {
        double[] s = a.clone();
        int n = s.length;
        double upper = QuickSelect.select(s, n / 2, n);
        if (n % 2 == 1) return upper;
        // QuickSelect leaves the n/2 smallest values in front of position n/2: the lower middle is their largest
        double lower = s[0];
        for (int i = 1; i < n / 2; i++) lower = Math.max(lower, s[i]);
        return 0.5 * (lower + upper);
    }

    private static double sigma(double[] a, double med) {
        double[] d = new double[a.length];
        for (int i = 0; i < a.length; i++) d[i] = Math.abs(a[i] - med);
        return Math.max(MIN_SIGMA, MAD_TO_SIGMA * median(d));
    }
}
