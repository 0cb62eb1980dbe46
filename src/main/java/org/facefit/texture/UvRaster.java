package org.facefit.texture;

/**
 * Scan conversion of mesh triangles in texture space: the pixels whose centres a triangle's UVs
 * cover, with the barycentric coordinates of each centre. Pixel (x, y) (column x, row y from the
 * top) has its centre at texture position u = (x + ½)/W, v = 1 − (y + ½)/H, the convention of
 * {@link org.facefit.image.Rgba#sampleUv}.
 */
public final class UvRaster {
    /** Receives one covered pixel and the barycentric coordinates of its centre in the triangle. */
    @FunctionalInterface
    public interface PixelVisitor {
        void visit(int x, int y, double b0, double b1, double b2);
    }

    /** Slack on the barycentric test so a centre on a shared edge is covered by both triangles. */
    private static final double EDGE_EPS = 1e-9;

    private UvRaster() {
    }

    /**
     * Visits the pixels of a {@code width} × {@code height} image whose centres lie in triangle
     * {@code t} of {@code triangles} (#F by 3 vertex ids) with UVs {@code uv} (#V by 2, OBJ
     * convention, v up). Degenerate (zero-area) or non-finite triangles visit nothing.
     */
    public static void triangle(double[] uv, int[] triangles, int t, int width, int height, PixelVisitor visitor) {
        int a = triangles[3 * t], b = triangles[3 * t + 1], c = triangles[3 * t + 2];
        double ax = uv[2 * a] * width, ay = (1 - uv[2 * a + 1]) * height;
        double bx = uv[2 * b] * width, by = (1 - uv[2 * b + 1]) * height;
        double cx = uv[2 * c] * width, cy = (1 - uv[2 * c + 1]) * height;
        double det = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
        if (!(Math.abs(det) > 0) || !Double.isFinite(det)) return;
        int x0 = Math.max(0, (int) Math.floor(Math.min(ax, Math.min(bx, cx)) - 0.5));
        int x1 = Math.min(width - 1, (int) Math.ceil(Math.max(ax, Math.max(bx, cx)) - 0.5));
        int y0 = Math.max(0, (int) Math.floor(Math.min(ay, Math.min(by, cy)) - 0.5));
        int y1 = Math.min(height - 1, (int) Math.ceil(Math.max(ay, Math.max(by, cy)) - 0.5));
        double inv = 1 / det;
        for (int y = y0; y <= y1; y++) {
            double py = y + 0.5;
            for (int x = x0; x <= x1; x++) {
                double px = x + 0.5;
                double l1 = ((px - ax) * (cy - ay) - (cx - ax) * (py - ay)) * inv;
                double l2 = ((bx - ax) * (py - ay) - (px - ax) * (by - ay)) * inv;
                double l0 = 1 - l1 - l2;
                if (l0 >= -EDGE_EPS && l1 >= -EDGE_EPS && l2 >= -EDGE_EPS) visitor.visit(x, y, l0, l1, l2);
            }
        }
    }

    /**
     * Marks into {@code mask} (W·H, row-major, top first) the pixel centres inside the closed polygon
     * of the vertices {@code loop} at their UVs (even–odd rule).
     */
    public static void polygon(double[] uv, int[] loop, int width, int height, boolean[] mask) {
        int n = loop.length;
        double[] xs = new double[n], ys = new double[n];
        for (int k = 0; k < n; k++) {
            xs[k] = uv[2 * loop[k]] * width;
            ys[k] = (1 - uv[2 * loop[k] + 1]) * height;
        }
        double[] cross = new double[n];
        for (int y = 0; y < height; y++) {
            double py = y + 0.5;
            int m = 0;
            for (int k = 0; k < n; k++) {
                int j = (k + 1) % n;
                if ((ys[k] <= py) != (ys[j] <= py)) cross[m++] = xs[k] + (py - ys[k]) / (ys[j] - ys[k]) * (xs[j] - xs[k]);
            }
            java.util.Arrays.sort(cross, 0, m);
            for (int q = 0; q + 1 < m; q += 2) {
                int from = Math.max(0, (int) Math.ceil(cross[q] - 0.5));
                int to = Math.min(width - 1, (int) Math.floor(cross[q + 1] - 0.5));
                for (int x = from; x <= to; x++) mask[y * width + x] = true;
            }
        }
    }
}
