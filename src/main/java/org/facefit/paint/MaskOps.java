package org.facefit.paint;

import boofcv.struct.image.GrayU8;

/** Small operations on 0/1 masks: dilation, bounding boxes, crops. */
final class MaskOps {
    private MaskOps() {
    }

    /** A rectangle of pixels, x0 and y0 inclusive, width and height positive. */
    record Box(int x0, int y0, int width, int height) {
        int x1() { return x0 + width; }

        int y1() { return y0 + height; }
    }

    /**
     * The mask dilated by {@code r} pixels in the chessboard metric (a square of side 2r + 1, as two separable
     * passes), then restricted to {@code allowed} (row-major; null for no restriction). The pixels of the mask itself
     * are always kept.
     */
    static GrayU8 dilate(GrayU8 m, int r, boolean[] allowed) {
        int w = m.width, h = m.height;
        GrayU8 out = new GrayU8(w, h);
        if (r <= 0) {
            System.arraycopy(m.data, 0, out.data, 0, w * h);
            return out;
        }
        byte[] tmp = new byte[w * h];
        for (int y = 0; y < h; y++) {
            int last = Integer.MIN_VALUE / 2;
            for (int x = 0; x < w + r; x++) {
                if (x < w && m.data[y * w + x] != 0) last = x;
                int t = x - r;
                if (t >= 0 && t < w && t - last <= r) tmp[y * w + t] = 1;
            }
            last = Integer.MAX_VALUE / 2;
            for (int x = w - 1; x >= -r; x--) {
                if (x >= 0 && m.data[y * w + x] != 0) last = x;
                int t = x + r;
                if (t >= 0 && t < w && last - t <= r) tmp[y * w + t] = 1;
            }
        }
        for (int x = 0; x < w; x++) {
            int last = Integer.MIN_VALUE / 2;
            for (int y = 0; y < h + r; y++) {
                if (y < h && tmp[y * w + x] != 0) last = y;
                int t = y - r;
                if (t >= 0 && t < h && t - last <= r) out.data[t * w + x] = 1;
            }
            last = Integer.MAX_VALUE / 2;
            for (int y = h - 1; y >= -r; y--) {
                if (y >= 0 && tmp[y * w + x] != 0) last = y;
                int t = y + r;
                if (t >= 0 && t < h && last - t <= r) out.data[t * w + x] = 1;
            }
        }
        if (allowed != null) {
            for (int i = 0; i < w * h; i++) if (!allowed[i] && m.data[i] == 0) out.data[i] = 0;
        }
        return out;
    }

    /** The bounding box of the mask's set pixels grown by {@code pad} and clipped to the image; null when empty. */
    static Box bounds(GrayU8 m, int pad) {
        int x0 = Integer.MAX_VALUE, y0 = Integer.MAX_VALUE, x1 = -1, y1 = -1;
        for (int y = 0; y < m.height; y++) {
            for (int x = 0; x < m.width; x++) {
                if (m.data[y * m.width + x] == 0) continue;
                x0 = Math.min(x0, x);
                y0 = Math.min(y0, y);
                x1 = Math.max(x1, x);
                y1 = Math.max(y1, y);
            }
        }
        if (x1 < 0) return null;
        x0 = Math.max(0, x0 - pad);
        y0 = Math.max(0, y0 - pad);
        x1 = Math.min(m.width - 1, x1 + pad);
        y1 = Math.min(m.height - 1, y1 + pad);
        return new Box(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
    }

    /** Copies a box of the mask. */
    static GrayU8 crop(GrayU8 m, Box b) {
        GrayU8 out = new GrayU8(b.width(), b.height());
        for (int y = 0; y < b.height(); y++) {
            System.arraycopy(m.data, (b.y0() + y) * m.width + b.x0(), out.data, y * b.width(), b.width());
        }
        return out;
    }

    /** Number of set pixels. */
    static int count(GrayU8 m) {
        int n = 0;
        for (byte v : m.data) if (v != 0) n++;
        return n;
    }
}
