package org.facefit.image;

import boofcv.struct.image.InterleavedU8;

/**
 * An RGBA image halved by 2 × 2 box averages until it fits a largest side: the same pixels as the
 * mipmap levels a renderer would sample it at when it is shown smaller, at a quarter of the memory
 * per halving.
 */
public final class Downsample {
    private Downsample() {
    }

    /** {@code img} itself when its sides are within {@code maxSide}, else a halved copy (halved again as needed). */
    public static InterleavedU8 toFit(InterleavedU8 img, int maxSide) {
        if (maxSide < 1) throw new IllegalArgumentException("maxSide must be positive, got " + maxSide);
        InterleavedU8 cur = img;
        while (cur.width > maxSide || cur.height > maxSide) cur = halve(cur);
        return cur;
    }

    /** Each pixel the mean of a 2 × 2 block (the last row or column of an odd side counted twice). */
    static InterleavedU8 halve(InterleavedU8 img) {
        int bands = img.numBands;
        int w = Math.max(1, (img.width + 1) / 2), h = Math.max(1, (img.height + 1) / 2);
        InterleavedU8 out = new InterleavedU8(w, h, bands);
        byte[] s = img.data, d = out.data;
        for (int y = 0; y < h; y++) {
            int y0 = Math.min(2 * y, img.height - 1), y1 = Math.min(2 * y + 1, img.height - 1);
            for (int x = 0; x < w; x++) {
                int x0 = Math.min(2 * x, img.width - 1), x1 = Math.min(2 * x + 1, img.width - 1);
                int a = img.getIndex(x0, y0), b = img.getIndex(x1, y0), c = img.getIndex(x0, y1), e = img.getIndex(x1, y1);
                int o = out.getIndex(x, y);
                for (int k = 0; k < bands; k++) {
                    int sum = (s[a + k] & 0xFF) + (s[b + k] & 0xFF) + (s[c + k] & 0xFF) + (s[e + k] & 0xFF);
                    d[o + k] = (byte) ((sum + 2) >> 2);
                }
            }
        }
        return out;
    }
}
