package org.facefit.landmarks;

import boofcv.struct.image.InterleavedU8;

/**
 * A square window on the photo, rotated by {@code angle} (radians, clockwise on screen since y points
 * down) about its centre: the crop that a model sees, resampled to its input size. Normalised crop
 * coordinates (u, v) in [0, 1]² map to photo pixels by p = c + R(angle)·((u − ½)·size, (v − ½)·size),
 * the projection MediaPipe uses to bring landmarks back from a crop.
 */
record CropWindow(double cx, double cy, double size, double angle) {
    CropWindow {
        if (!(size > 0) || !Double.isFinite(cx) || !Double.isFinite(cy) || !Double.isFinite(angle)) {
            throw new IllegalArgumentException("crop window " + cx + ", " + cy + ", " + size + ", " + angle);
        }
    }

    /** Photo x of crop point (u, v). */
    double photoX(double u, double v) {
        return cx + Math.cos(angle) * (u - 0.5) * size - Math.sin(angle) * (v - 0.5) * size;
    }

    /** Photo y of crop point (u, v). */
    double photoY(double u, double v) {
        return cy + Math.sin(angle) * (u - 0.5) * size + Math.cos(angle) * (v - 0.5) * size;
    }

    /**
     * The window resampled (bilinear) to an n × n RGB tensor, row-major, values scaled from [0, 255]
     * to [lo, hi]. Outside the photo: black when {@code blackBorder}, else the nearest border pixel.
     * {@code mirror} flips the crop left–right (u → 1 − u). The same samples as
     * {@code Rgba.sample} (pixel centres at +½, clamped at the border), read straight from the photo's
     * bytes: no call or allocation per sample.
     */
    float[] tensor(InterleavedU8 photo, int n, float lo, float hi, boolean blackBorder, boolean mirror) {
        float[] out = new float[n * n * 3];
        byte[] d = photo.data;
        int w = photo.width, h = photo.height, stride = photo.stride, bands = photo.numBands, first = photo.startIndex;
        double scale = (hi - lo) / 255.0;
        double c = Math.cos(angle) * size / n, s = Math.sin(angle) * size / n;
        int k = 0;
        for (int j = 0; j < n; j++) {
            double dv = j + 0.5 - n / 2.0;
            for (int i = 0; i < n; i++) {
                double du = (mirror ? n - i - 0.5 : i + 0.5) - n / 2.0;
                double x = cx + c * du - s * dv, y = cy + s * du + c * dv;
                if (blackBorder && (x < 0 || y < 0 || x > w || y > h)) {
                    out[k++] = lo;
                    out[k++] = lo;
                    out[k++] = lo;
                    continue;
                }
                double px = x - 0.5 > 0 ? Math.min(x - 0.5, w - 1) : 0, py = y - 0.5 > 0 ? Math.min(y - 0.5, h - 1) : 0;
                int x0 = (int) px, y0 = (int) py;
                double fx = px - x0, fy = py - y0;
                int k00 = first + y0 * stride + x0 * bands;
                int k10 = x0 + 1 < w ? k00 + bands : k00;
                int k01 = y0 + 1 < h ? k00 + stride : k00;
                int k11 = x0 + 1 < w ? k01 + bands : k01;
                for (int ch = 0; ch < 3; ch++) {
                    double top = (d[k00 + ch] & 0xFF) * (1 - fx) + (d[k10 + ch] & 0xFF) * fx;
                    double bottom = (d[k01 + ch] & 0xFF) * (1 - fx) + (d[k11 + ch] & 0xFF) * fx;
                    out[k++] = (float) (lo + scale * (top * (1 - fy) + bottom * fy));
                }
            }
        }
        return out;
    }

    /** The same window enlarged by {@code factor} about its centre. */
    CropWindow scaled(double factor) { return new CropWindow(cx, cy, size * factor, angle); }
}
