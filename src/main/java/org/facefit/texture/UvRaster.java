package org.facefit.texture;

import java.util.Arrays;
import org.facefit.image.Rgba;
import org.facefit.image.TriangleRaster;

/**
 * Scan conversion of mesh triangles and polygons in texture space: the pixels whose centres a
 * triangle's UVs (or a closed loop's) cover, with the barycentric coordinates of each centre.
 * Pixel (x, y) (column x, row y from the top) has its centre at texture position
 * u = (x + ½)/W, v = 1 − (y + ½)/H, the convention of {@link Rgba#sampleUv}.
 */
public final class UvRaster {
    /** Slack on the barycentric test so a centre on a shared edge is covered by both triangles. */
    private static final double EDGE_EPS = 1e-9;

    private UvRaster() {
    }

    /**
     * Visits the pixels of a {@code width} × {@code height} image whose centres lie in triangle
     * {@code t} of {@code triangles} (#F by 3 vertex ids) with UVs {@code uv} (#V by 2, OBJ
     * convention, v up), with the barycentric coordinates of each centre ({@link TriangleRaster}).
     * Degenerate (zero-area) or non-finite triangles visit nothing.
     */
    public static void triangle(double[] uv, int[] triangles, int t, int width, int height, TriangleRaster.Visitor visitor) {
        int a = triangles[3 * t], b = triangles[3 * t + 1], c = triangles[3 * t + 2];
        TriangleRaster.pixels(width, height, EDGE_EPS).fill(
                uv[2 * a] * width, (1 - uv[2 * a + 1]) * height,
                uv[2 * b] * width, (1 - uv[2 * b + 1]) * height,
                uv[2 * c] * width, (1 - uv[2 * c + 1]) * height, visitor);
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
        polygon(xs, ys, width, height, mask);
    }

    /**
     * Marks into {@code mask} (W·H, row-major, top first) the pixel centres inside the closed polygon (xs, ys) in pixel
     * coordinates, pixel (x, y) centred at (x + ½, y + ½) (even–odd rule).
     */
    public static void polygon(double[] xs, double[] ys, int width, int height, boolean[] mask) {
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
