package org.facefit.paint;

import java.util.Arrays;
import org.facefit.mesh.Mesh;
import org.facefit.texture.UvRaster;

/**
 * A face mesh's texture layout rasterised in software (GL-free): for every texel of a W × H texture, the triangle
 * whose UVs cover its centre and the barycentric coordinates there, so that per-vertex quantities (labels, normals,
 * positions) can be drawn into texture space. Texel (x, y) has its centre at u = (x + ½)/W, v = 1 − (y + ½)/H
 * ({@link UvRaster}).
 */
public final class TextureLayout {
    private final int width;
    private final int height;
    private final int[] triangles;
    private final int[] triangle;
    private final float[] bary;
    private final double[] vertexUv;

    private TextureLayout(int width, int height, int[] triangles, int[] triangle, float[] bary, double[] vertexUv) {
        this.width = width;
        this.height = height;
        this.triangles = triangles;
        this.triangle = triangle;
        this.bary = bary;
        this.vertexUv = vertexUv;
    }

    /**
     * Rasterises the mesh's corner UVs; where two triangles cover a texel the later one wins.
     *
     * @throws PaintInputException when the mesh has no texture coordinates
     */
    public static TextureLayout of(Mesh mesh, int width, int height) {
        if (!mesh.hasTexCoords()) throw new PaintInputException("the face mesh has no texture coordinates");
        int nt = mesh.triangleCount();
        double[] tc = mesh.texCoords();
        int[] corner = mesh.triangleTexCoords();
        double[] cornerUv = new double[6 * nt];
        int[] cornerTris = new int[3 * nt];
        for (int k = 0; k < 3 * nt; k++) {
            cornerUv[2 * k] = tc[2 * corner[k]];
            cornerUv[2 * k + 1] = tc[2 * corner[k] + 1];
            cornerTris[k] = k;
        }
        int[] tri = new int[width * height];
        Arrays.fill(tri, -1);
        float[] bary = new float[3 * width * height];
        for (int t = 0; t < nt; t++) {
            final int tt = t;
            UvRaster.triangle(cornerUv, cornerTris, t, width, height, (x, y, l0, l1, l2) -> {
                int i = y * width + x;
                tri[i] = tt;
                bary[3 * i] = (float) l0;
                bary[3 * i + 1] = (float) l1;
                bary[3 * i + 2] = (float) l2;
            });
        }
        double[] vuv = new double[2 * mesh.vertexCount()];
        Arrays.fill(vuv, Double.NaN);
        int[] tris = mesh.triangles().clone();
        for (int k = 0; k < 3 * nt; k++) {
            int v = tris[k];
            if (!Double.isNaN(vuv[2 * v])) continue;
            vuv[2 * v] = cornerUv[2 * k];
            vuv[2 * v + 1] = cornerUv[2 * k + 1];
        }
        return new TextureLayout(width, height, tris, tri, bary, vuv);
    }

    public int width() { return width; }

    public int height() { return height; }

    /** The triangle covering the texel, −1 for none. */
    public int triangle(int x, int y) { return triangle[y * width + x]; }

    /** True where a triangle covers the texel, row-major. */
    public boolean[] covered() {
        boolean[] c = new boolean[triangle.length];
        for (int i = 0; i < c.length; i++) c[i] = triangle[i] >= 0;
        return c;
    }

    /**
     * Interpolates a per-vertex quantity of {@code dims} numbers at every covered texel into {@code out}
     * (texel-major, {@code dims} per texel); uncovered texels are left as they are.
     */
    public void interpolate(double[] perVertex, int dims, float[] out) {
        for (int i = 0; i < triangle.length; i++) {
            int t = triangle[i];
            if (t < 0) continue;
            for (int d = 0; d < dims; d++) {
                double s = 0;
                for (int c = 0; c < 3; c++) s += bary[3 * i + c] * perVertex[dims * triangles[3 * t + c] + d];
                out[dims * i + d] = (float) s;
            }
        }
    }

    /**
     * Per texel the label with the largest barycentric weight among the covering triangle's corners' labels
     * ({@code labels} per vertex, −1 for none); −1 where no triangle covers the texel or where unlabelled corners
     * weigh more than every label.
     */
    public int[] labels(int[] labels) {
        int[] out = new int[triangle.length];
        Arrays.fill(out, -1);
        for (int i = 0; i < triangle.length; i++) {
            int t = triangle[i];
            if (t < 0) continue;
            int best = -1;
            double bestW = 0, none = 0;
            for (int c = 0; c < 3; c++) {
                int l = labels[triangles[3 * t + c]];
                double w = 0;
                for (int d = 0; d < 3; d++) if (labels[triangles[3 * t + d]] == l) w += bary[3 * i + d];
                if (l < 0) none = w;
                else if (w > bestW) {
                    bestW = w;
                    best = l;
                }
            }
            out[i] = bestW >= none ? best : -1;
        }
        return out;
    }

    /** Texel position (x, y) of a vertex at one of its corner UVs; NaN for a vertex in no triangle. */
    public double[] texel(int vertex) {
        return new double[] {vertexUv[2 * vertex] * width, (1 - vertexUv[2 * vertex + 1]) * height};
    }
}
