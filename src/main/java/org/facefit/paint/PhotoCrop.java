package org.facefit.paint;

import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;

/**
 * The photo as the analogy uses it: the face silhouette's bounding box grown by {@link #PAD} of the outer-eye
 * distance ({@link #PAD_TOP} upwards), resampled so that the outer-eye distance becomes a given number of pixels (the texture's), with the
 * landmarks carried along. A reduction averages {@code k × k} bilinear samples per pixel (k = ⌈1/scale⌉, at most
 * {@value #MAX_SUPERSAMPLE}) so that a large photo does not alias.
 *
 * @param image the cropped, scaled photo (RGBA)
 * @param xy    the landmarks in its pixels, x, y interleaved (all 478)
 * @param scale pixels of {@code image} per photo pixel
 * @param x0    the crop's left edge in photo pixels
 * @param y0    the crop's top edge in photo pixels
 */
public record PhotoCrop(InterleavedU8 image, double[] xy, double scale, double x0, double y0) {
    static final double PAD = 0.25;
    /**
     * Above the silhouette (its top is near the hairline) the crop keeps this much of the eye distance: the hair. The
     * paint layout's scalp reaches about 1.3 eye distances above the outline's top in the face warp; a texel whose
     * place falls outside the crop could only copy the crop's edge.
     */
    static final double PAD_TOP = 1.5;
    static final int MAX_SUPERSAMPLE = 4;

    /**
     * @param xyz         the landmarks, x, y, z interleaved
     * @param eyeDistance the wanted outer-eye distance in pixels
     */
    static PhotoCrop of(InterleavedU8 photo, double[] xyz, double eyeDistance) {
        int n = xyz.length / 3;
        double eye = Math.hypot(xyz[3 * 263] - xyz[3 * 33], xyz[3 * 263 + 1] - xyz[3 * 33 + 1]);
        double scale = eyeDistance / eye;
        double bx0 = Double.POSITIVE_INFINITY, by0 = bx0, bx1 = -bx0, by1 = -bx0;
        for (int i : MediaPipeRegions.embedded().get("silhouette")) {
            bx0 = Math.min(bx0, xyz[3 * i]);
            bx1 = Math.max(bx1, xyz[3 * i]);
            by0 = Math.min(by0, xyz[3 * i + 1]);
            by1 = Math.max(by1, xyz[3 * i + 1]);
        }
        double pad = PAD * eye;
        bx0 = Math.max(0, bx0 - pad);
        by0 = Math.max(0, by0 - PAD_TOP * eye);
        bx1 = Math.min(photo.width, bx1 + pad);
        by1 = Math.min(photo.height, by1 + pad);
        int w = Math.max(1, (int) Math.round((bx1 - bx0) * scale)), h = Math.max(1, (int) Math.round((by1 - by0) * scale));
        int k = Math.max(1, Math.min(MAX_SUPERSAMPLE, (int) Math.ceil(1 / scale)));
        InterleavedU8 out = Rgba.create(w, h);
        double[] c = new double[4];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                double r = 0, g = 0, b = 0;
                for (int j = 0; j < k; j++) {
                    for (int i = 0; i < k; i++) {
                        double px = bx0 + (x + (i + 0.5) / k) / scale - 0.5, py = by0 + (y + (j + 0.5) / k) / scale - 0.5;
                        Rgba.sample(photo, px, py, c);
                        r += c[0];
                        g += c[1];
                        b += c[2];
                    }
                }
                double kk = k * k;
                Rgba.setRgb(out, x, y, (int) Math.round(r / kk), (int) Math.round(g / kk), (int) Math.round(b / kk));
            }
        }
        double[] xy = new double[2 * n];
        for (int i = 0; i < n; i++) {
            xy[2 * i] = (xyz[3 * i] - bx0) * scale;
            xy[2 * i + 1] = (xyz[3 * i + 1] - by0) * scale;
        }
        return new PhotoCrop(out, xy, scale, bx0, by0);
    }

    /** A per-pixel flag of the whole photo (row-major) taken at the crop's pixels (nearest photo pixel). */
    boolean[] crop(boolean[] whole, int photoWidth, int photoHeight) {
        int w = image.width, h = image.height;
        boolean[] out = new boolean[w * h];
        for (int y = 0; y < h; y++) {
            int py = Math.min(photoHeight - 1, Math.max(0, (int) Math.floor(y0 + (y + 0.5) / scale)));
            for (int x = 0; x < w; x++) {
                int px = Math.min(photoWidth - 1, Math.max(0, (int) Math.floor(x0 + (x + 0.5) / scale)));
                out[y * w + x] = whole[py * photoWidth + px];
            }
        }
        return out;
    }
}
