package org.facefit.mapping;

import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;

/**
 * Draws a UV mesh over a texture image (core, no AWT): edges as 1-pixel lines, flipped triangles'
 * edges in another colour, and optional points (e.g. the texture feature points) as small crosses.
 */
public final class UvOverlay {
    public static final int EDGE = 0xFF20E0FF, FLIPPED = 0xFFFF2020, POINT = 0xFFFFFF00;

    private UvOverlay() {}

    /**
     * @param texture   drawn into a copy
     * @param triangles #F by 3
     * @param uv        #V by 2 (v up)
     * @param flipped   per triangle, or null
     * @param pointsPx  #P by 2 texture pixels (y down), or null
     */
    public static InterleavedU8 draw(InterleavedU8 texture, int[] triangles, double[] uv, boolean[] flipped, double[] pointsPx) {
        InterleavedU8 img = texture.clone();
        int w = img.width, h = img.height;
        for (int pass = 0; pass < 2; pass++) {
            for (int t = 0; t < triangles.length / 3; t++) {
                boolean f = flipped != null && flipped[t];
                if (f != (pass == 1)) continue;
                for (int c = 0; c < 3; c++) {
                    int a = triangles[3 * t + c], b = triangles[3 * t + (c + 1) % 3];
                    line(img, uv[2 * a] * w, (1 - uv[2 * a + 1]) * h, uv[2 * b] * w, (1 - uv[2 * b + 1]) * h, f ? FLIPPED : EDGE);
                }
            }
        }
        if (pointsPx != null) {
            for (int k = 0; k < pointsPx.length / 2; k++) {
                double x = pointsPx[2 * k], y = pointsPx[2 * k + 1];
                line(img, x - 3, y, x + 3, y, POINT);
                line(img, x, y - 3, x, y + 3, POINT);
            }
        }
        return img;
    }

    /** A line in pixel coordinates (pixel (i, j) covers [i, i+1) × [j, j+1)), clipped to the image. */
    static void line(InterleavedU8 img, double x0, double y0, double x1, double y1, int argb) {
        double len = Math.max(Math.abs(x1 - x0), Math.abs(y1 - y0));
        if (!(len < 1e5)) return; // wild coordinates: skip
        int n = (int) Math.ceil(len) + 1;
        for (int i = 0; i <= n; i++) {
            double s = (double) i / n;
            int x = (int) Math.floor(x0 + s * (x1 - x0)), y = (int) Math.floor(y0 + s * (y1 - y0));
            if (x >= 0 && y >= 0 && x < img.width && y < img.height) Rgba.set(img, x, y, argb);
        }
    }
}
