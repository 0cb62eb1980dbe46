package org.facefit.image;

import boofcv.struct.image.InterleavedU8;

/**
 * Plain opaque drawing into an RGBA {@link InterleavedU8} without AWT: filled rectangles, lines,
 * one image pasted into another. Everything is clipped to the image.
 */
public final class Draw {
    private Draw() {
    }

    /** Fills the rectangle [x, x + w) × [y, y + h) with an opaque 0xRRGGBB colour. */
    public static void fillRect(InterleavedU8 img, int x, int y, int w, int h, int rgb) {
        int x0 = Math.max(0, x), y0 = Math.max(0, y), x1 = Math.min(img.width, x + w), y1 = Math.min(img.height, y + h);
        int r = rgb >> 16 & 0xFF, g = rgb >> 8 & 0xFF, b = rgb & 0xFF;
        for (int j = y0; j < y1; j++) for (int i = x0; i < x1; i++) Rgba.setRgb(img, i, j, r, g, b);
    }

    /** A line from (x0, y0) to (x1, y1), {@code thickness} pixels wide (Bresenham with square pens). */
    public static void line(InterleavedU8 img, int x0, int y0, int x1, int y1, int thickness, int rgb) {
        int dx = Math.abs(x1 - x0), dy = -Math.abs(y1 - y0), sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1, err = dx + dy;
        int half = thickness / 2;
        while (true) {
            fillRect(img, x0 - half, y0 - half, thickness, thickness, rgb);
            if (x0 == x1 && y0 == y1) return;
            int e2 = 2 * err;
            if (e2 >= dy) {
                err += dy;
                x0 += sx;
            }
            if (e2 <= dx) {
                err += dx;
                y0 += sy;
            }
        }
    }

    /** Copies {@code src} into {@code dst} with its top-left corner at (x, y). */
    public static void paste(InterleavedU8 dst, InterleavedU8 src, int x, int y) {
        for (int j = 0; j < src.height; j++) {
            int ty = y + j;
            if (ty < 0 || ty >= dst.height) continue;
            for (int i = 0; i < src.width; i++) {
                int tx = x + i;
                if (tx >= 0 && tx < dst.width) Rgba.set(dst, tx, ty, Rgba.get(src, i, j));
            }
        }
    }
}
