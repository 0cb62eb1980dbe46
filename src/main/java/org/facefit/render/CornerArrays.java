package org.facefit.render;

import java.util.Arrays;
import org.facefit.mesh.Mesh;

/**
 * Expands an indexed {@link Mesh} into the non-indexed arrays OpenGL draws: one GL vertex per triangle
 * corner (#F·3 of them), so that per-corner UVs and normals (seams) need no vertex splitting and the
 * shader can tell the corner by {@code gl_VertexID % 3} (wireframe by barycentrics). Pure arithmetic,
 * no GL.
 */
final class CornerArrays {
    private CornerArrays() {
    }

    /** #F·3 by 3 corner positions. */
    static float[] positions(Mesh mesh, float[] dest) {
        int[] t = mesh.triangles();
        double[] p = mesh.positions();
        float[] out = sized(dest, t.length * 3);
        for (int c = 0; c < t.length; c++) {
            int v = 3 * t[c];
            out[3 * c] = (float) p[v];
            out[3 * c + 1] = (float) p[v + 1];
            out[3 * c + 2] = (float) p[v + 2];
        }
        return out;
    }

    /**
     * #F·3 by 3 corner normals: the mesh's own per-corner normals when it has them, else smooth
     * per-vertex normals, each the area-weighted sum of the incident triangles' normals (the
     * unnormalised cross product weighs by area), normalised.
     */
    static float[] normals(Mesh mesh, float[] dest) {
        return normals(mesh, dest, null);
    }

    /** {@link #normals(Mesh, float[])} with a #V·3 scratch array for the vertex normals (reused when the size fits). */
    static float[] normals(Mesh mesh, float[] dest, double[] vertexScratch) {
        int[] t = mesh.triangles();
        float[] out = sized(dest, t.length * 3);
        if (mesh.hasNormals()) {
            double[] n = mesh.normals();
            int[] tn = mesh.triangleNormals();
            for (int c = 0; c < t.length; c++) {
                int i = 3 * tn[c];
                double x = n[i], y = n[i + 1], z = n[i + 2];
                double len = Math.sqrt(x * x + y * y + z * z);
                double s = len > 0 ? 1 / len : 0;
                out[3 * c] = (float) (x * s);
                out[3 * c + 1] = (float) (y * s);
                out[3 * c + 2] = (float) (z * s);
            }
            return out;
        }
        double[] vn = smoothVertexNormals(mesh, vertexScratch);
        for (int c = 0; c < t.length; c++) {
            int i = 3 * t[c];
            out[3 * c] = (float) vn[i];
            out[3 * c + 1] = (float) vn[i + 1];
            out[3 * c + 2] = (float) vn[i + 2];
        }
        return out;
    }

    /** #V by 3 unit vertex normals, area-weighted; a vertex with no (non-degenerate) triangle gets (0, 0, 0). */
    static double[] smoothVertexNormals(Mesh mesh) {
        return smoothVertexNormals(mesh, null);
    }

    /** {@link #smoothVertexNormals(Mesh)} into {@code scratch} when it has #V·3 entries (no allocation per frame). */
    static double[] smoothVertexNormals(Mesh mesh, double[] scratch) {
        double[] p = mesh.positions();
        int[] t = mesh.triangles();
        double[] n = scratch != null && scratch.length == p.length ? scratch : new double[p.length];
        Arrays.fill(n, 0);
        for (int f = 0; f < t.length; f += 3) {
            int a = 3 * t[f], b = 3 * t[f + 1], c = 3 * t[f + 2];
            double ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
            double vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
            double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
            n[a] += nx;
            n[a + 1] += ny;
            n[a + 2] += nz;
            n[b] += nx;
            n[b + 1] += ny;
            n[b + 2] += nz;
            n[c] += nx;
            n[c + 1] += ny;
            n[c + 2] += nz;
        }
        for (int i = 0; i < n.length; i += 3) {
            double len = Math.sqrt(n[i] * n[i] + n[i + 1] * n[i + 1] + n[i + 2] * n[i + 2]);
            if (len > 0) {
                n[i] /= len;
                n[i + 1] /= len;
                n[i + 2] /= len;
            }
        }
        return n;
    }

    /** #F·3 by 2 corner UVs (OBJ convention, v up), or zeros when the mesh has none. */
    static float[] texCoords(Mesh mesh, float[] dest) {
        int[] t = mesh.triangles();
        float[] out = sized(dest, t.length * 2);
        if (!mesh.hasTexCoords()) {
            Arrays.fill(out, 0f);
            return out;
        }
        double[] uv = mesh.texCoords();
        int[] tc = mesh.triangleTexCoords();
        for (int c = 0; c < t.length; c++) {
            int i = 2 * tc[c];
            out[2 * c] = (float) uv[i];
            out[2 * c + 1] = (float) uv[i + 1];
        }
        return out;
    }

    /**
     * #F·3 by 2 corner scalars for the per-triangle overlay: (value, 1) for a finite value, (0, 0)
     * where the value is NaN or the array is null (the shader then keeps the surface colour).
     */
    static float[] triangleScalars(float[] perTriangle, int triangleCount, float[] dest) {
        float[] out = sized(dest, triangleCount * 6);
        for (int f = 0; f < triangleCount; f++) {
            float v = perTriangle == null || f >= perTriangle.length ? Float.NaN : perTriangle[f];
            boolean ok = Float.isFinite(v);
            for (int k = 0; k < 3; k++) {
                out[6 * f + 2 * k] = ok ? v : 0f;
                out[6 * f + 2 * k + 1] = ok ? 1f : 0f;
            }
        }
        return out;
    }

    private static float[] sized(float[] dest, int n) {
        return dest != null && dest.length == n ? dest : new float[n];
    }
}
