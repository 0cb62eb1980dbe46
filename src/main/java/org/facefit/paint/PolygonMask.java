package org.facefit.paint;

import java.util.Arrays;

/** Scan conversion of closed polygons in pixel coordinates (pixel (x, y) has its centre at (x + ½, y + ½)). */
final class PolygonMask {
    private PolygonMask() {
    }

    /** Marks the pixel centres inside the polygon (xs, ys) by the even–odd rule. */
    static void fill(double[] xs, double[] ys, int width, int height, boolean[] mask) {
        int n = xs.length;
        double[] cross = new double[n];
        for (int y = 0; y < height; y++) {
            double py = y + 0.5;
            int m = 0;
            for (int k = 0; k < n; k++) {
                int j = (k + 1) % n;
                if ((ys[k] <= py) != (ys[j] <= py)) cross[m++] = xs[k] + (py - ys[k]) / (ys[j] - ys[k]) * (xs[j] - xs[k]);
            }
            Arrays.sort(cross, 0, m);
            for (int q = 0; q + 1 < m; q += 2) {
                int from = Math.max(0, (int) Math.ceil(cross[q] - 0.5));
                int to = Math.min(width - 1, (int) Math.floor(cross[q + 1] - 0.5));
                for (int x = from; x <= to; x++) mask[y * width + x] = true;
            }
        }
    }
}
