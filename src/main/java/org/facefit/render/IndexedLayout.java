package org.facefit.render;

import java.util.Arrays;
import org.facefit.mesh.Mesh;

/**
 * Indexed drawing of a {@link Mesh}: one GL vertex per distinct (vertex, UV corner, normal corner)
 * triple, so that vertices are shared between triangles and split only along seams where the UVs (or
 * the mesh's own normals) differ. A software rasteriser (llvmpipe) shades each GL vertex once instead
 * of once per triangle corner, and an upload of changed positions, normals and UVs is about #V instead
 * of #F·3 entries. Pure arithmetic, no GL; rebuilt only when the mesh's triangles or corner indices change.
 */
final class IndexedLayout implements VertexLayout {
    private final int[] triangles, texCorners, normalCorners;
    /** Per GL vertex: the mesh vertex, its UV index (-1: none), its normal index (-1: smooth). */
    final int[] vertexOf, uvOf, normalOf;
    /** #F·3 indices into the GL vertices. */
    final int[] indices;

    private IndexedLayout(Mesh mesh) {
        triangles = mesh.triangles();
        texCorners = mesh.hasTexCoords() ? mesh.triangleTexCoords() : null;
        normalCorners = mesh.hasNormals() ? mesh.triangleNormals() : null;
        int corners = triangles.length;
        int[] head = new int[mesh.vertexCount()];
        Arrays.fill(head, -1);
        int[] next = new int[corners];
        int[] vOf = new int[corners], uOf = new int[corners], nOf = new int[corners];
        indices = new int[corners];
        int count = 0;
        for (int c = 0; c < corners; c++) {
            int v = triangles[c];
            int u = texCorners != null ? texCorners[c] : -1;
            int n = normalCorners != null ? normalCorners[c] : -1;
            int g = head[v];
            while (g >= 0 && (uOf[g] != u || nOf[g] != n)) g = next[g];
            if (g < 0) {
                g = count++;
                vOf[g] = v;
                uOf[g] = u;
                nOf[g] = n;
                next[g] = head[v];
                head[v] = g;
            }
            indices[c] = g;
        }
        vertexOf = Arrays.copyOf(vOf, count);
        uvOf = Arrays.copyOf(uOf, count);
        normalOf = Arrays.copyOf(nOf, count);
    }

    /** The layout of {@code mesh}: {@code old} again when the mesh's triangles and corner indices are unchanged. */
    static IndexedLayout of(Mesh mesh, IndexedLayout old) {
        return old != null && old.matches(mesh) ? old : new IndexedLayout(mesh);
    }

    boolean matches(Mesh mesh) {
        return same(triangles, mesh.triangles())
                && same(texCorners, mesh.hasTexCoords() ? mesh.triangleTexCoords() : null)
                && same(normalCorners, mesh.hasNormals() ? mesh.triangleNormals() : null);
    }

    /** Whether {@code other} was built from the same triangles and corner indices (then it is the same layout). */
    boolean sameAs(IndexedLayout other) {
        return other == this || other != null && same(triangles, other.triangles) && same(texCorners, other.texCorners)
                && same(normalCorners, other.normalCorners);
    }

    private static boolean same(int[] a, int[] b) {
        return a == b || Arrays.equals(a, b);
    }

    int vertexCount() { return vertexOf.length; }

    @Override
    public float[] positions(Mesh mesh, float[] dest) {
        double[] p = mesh.positions();
        float[] out = sized(dest, 3 * vertexOf.length);
        for (int g = 0; g < vertexOf.length; g++) {
            int v = 3 * vertexOf[g];
            out[3 * g] = (float) p[v];
            out[3 * g + 1] = (float) p[v + 1];
            out[3 * g + 2] = (float) p[v + 2];
        }
        return out;
    }

    /** The mesh's own normals where it has them, else smooth area-weighted ones ({@link CornerArrays#smoothVertexNormals}). */
    @Override
    public float[] normals(Mesh mesh, float[] dest, double[] vertexScratch) {
        float[] out = sized(dest, 3 * vertexOf.length);
        double[] n = normalCorners != null ? mesh.normals() : CornerArrays.smoothVertexNormals(mesh, vertexScratch);
        for (int g = 0; g < vertexOf.length; g++) {
            int i = 3 * (normalCorners != null ? normalOf[g] : vertexOf[g]);
            double x = n[i], y = n[i + 1], z = n[i + 2];
            double s = 1;
            if (normalCorners != null) {
                double len = Math.sqrt(x * x + y * y + z * z);
                s = len > 0 ? 1 / len : 0;
            }
            out[3 * g] = (float) (x * s);
            out[3 * g + 1] = (float) (y * s);
            out[3 * g + 2] = (float) (z * s);
        }
        return out;
    }

    @Override
    public float[] texCoords(Mesh mesh, float[] dest) {
        float[] out = sized(dest, 2 * vertexOf.length);
        if (texCorners == null || !mesh.hasTexCoords()) {
            Arrays.fill(out, 0f);
            return out;
        }
        double[] uv = mesh.texCoords();
        for (int g = 0; g < vertexOf.length; g++) {
            int i = 2 * uvOf[g];
            out[2 * g] = (float) uv[i];
            out[2 * g + 1] = (float) uv[i + 1];
        }
        return out;
    }

    private static float[] sized(float[] dest, int n) {
        return dest != null && dest.length == n ? dest : new float[n];
    }
}
