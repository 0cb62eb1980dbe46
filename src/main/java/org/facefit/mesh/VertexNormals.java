package org.facefit.mesh;

import java.util.Arrays;

/**
 * Angle-weighted vertex normals (Thürmer and Wüthrich 1998): each triangle adds its unit normal
 * times its interior angle at the vertex, so the result does not depend on how a surface is
 * triangulated. Zero-area triangles add nothing; a vertex with no usable triangle gets (0, 0, 0).
 */
public final class VertexNormals {
    private VertexNormals() {
    }

    /** #V by 3 unit normals of the mesh. */
    public static double[] compute(Mesh mesh) {
        return compute(mesh.positions(), mesh.triangles(), mesh.vertexCount(), null);
    }

    /**
     * #V by 3 unit normals into {@code dest} (allocated if null or of the wrong length).
     */
    public static double[] compute(double[] positions, int[] triangles, int vertexCount, double[] dest) {
        double[] n = dest != null && dest.length == 3 * vertexCount ? dest : new double[3 * vertexCount];
        Arrays.fill(n, 0);
        double[] fn = new double[3];
        int f = triangles.length / 3;
        for (int t = 0; t < f; t++) {
            TriangleGeometry.normal(positions, triangles, t, fn);
            if (fn[0] == 0 && fn[1] == 0 && fn[2] == 0) continue;
            for (int c = 0; c < 3; c++) {
                int v = triangles[3 * t + c];
                double w = TriangleGeometry.angle(positions, triangles, t, c);
                if (!Double.isFinite(w)) continue;
                n[3 * v] += w * fn[0];
                n[3 * v + 1] += w * fn[1];
                n[3 * v + 2] += w * fn[2];
            }
        }
        for (int v = 0; v < vertexCount; v++) {
            double len = Math.sqrt(n[3 * v] * n[3 * v] + n[3 * v + 1] * n[3 * v + 1] + n[3 * v + 2] * n[3 * v + 2]);
            if (len > 0) { n[3 * v] /= len; n[3 * v + 1] /= len; n[3 * v + 2] /= len; }
        }
        return n;
    }
}
