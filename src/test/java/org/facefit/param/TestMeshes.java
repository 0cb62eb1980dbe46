package org.facefit.param;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;

/** Meshes for the parameterization tests. */
final class TestMeshes {
    private TestMeshes() {}

    /**
     * An n by n grid of the unit square in the z = 0 plane, interior vertices jittered by up to
     * {@code jitter} cells, optionally with a square hole of {@code hole} cells in the middle.
     */
    static Mesh grid(int n, double jitter, int hole, long seed) {
        Random r = new Random(seed);
        double[] p = new double[3 * n * n];
        for (int y = 0; y < n; y++) for (int x = 0; x < n; x++) {
            int v = y * n + x;
            boolean inner = x > 0 && y > 0 && x < n - 1 && y < n - 1;
            double h = 1.0 / (n - 1);
            p[3 * v] = x * h + (inner ? (r.nextDouble() - 0.5) * jitter * h : 0);
            p[3 * v + 1] = y * h + (inner ? (r.nextDouble() - 0.5) * jitter * h : 0);
        }
        int lo = (n - 1 - hole) / 2, hi = lo + hole;
        List<Integer> tris = new ArrayList<>();
        for (int y = 0; y < n - 1; y++) for (int x = 0; x < n - 1; x++) {
            if (hole > 0 && x >= lo && x < hi && y >= lo && y < hi) continue;
            int a = y * n + x, b = a + 1, c = a + n, d = c + 1;
            tris.add(a); tris.add(b); tris.add(d);
            tris.add(a); tris.add(d); tris.add(c);
        }
        int[] t = tris.stream().mapToInt(Integer::intValue).toArray();
        // vertices strictly inside a hole stay unreferenced: they belong to no region
        return Mesh.of(p, t);
    }

    /** Height (decimetres) below which the neck starts: the face region stays clear of the neck opening. */
    static final double CHIN_Y = 6.5;

    /**
     * The front of the embedded head: triangles with all vertices in front of the mid-depth plane
     * and above {@link #CHIN_Y}; a disk with three holes (mouth, eyes) not touching the neck.
     */
    static MeshRegion headFace(Mesh head) {
        double[] p = head.positions();
        double minz = Double.POSITIVE_INFINITY, maxz = Double.NEGATIVE_INFINITY;
        for (int v = 0; v < head.vertexCount(); v++) { minz = Math.min(minz, p[3 * v + 2]); maxz = Math.max(maxz, p[3 * v + 2]); }
        double z0 = (minz + maxz) / 2;
        List<Integer> ts = new ArrayList<>();
        for (int t = 0; t < head.triangleCount(); t++) {
            boolean front = true;
            for (int c = 0; c < 3; c++) front &= p[3 * head.vertex(t, c) + 2] > z0 && p[3 * head.vertex(t, c) + 1] > CHIN_Y;
            if (front) ts.add(t);
        }
        return MeshRegion.of(head, ts.stream().mapToInt(Integer::intValue).toArray());
    }

    static Mesh head() {
        return EmbeddedData.genericHead();
    }

    /** UVs of the loop's vertices taken from a linear function of their (x, y). */
    static double[] linear(double[] p, int[] vertices, double[] coef) {
        double[] uv = new double[2 * vertices.length];
        for (int k = 0; k < vertices.length; k++) {
            double x = p[3 * vertices[k]], y = p[3 * vertices[k] + 1];
            uv[2 * k] = coef[0] * x + coef[1] * y + coef[2];
            uv[2 * k + 1] = coef[3] * x + coef[4] * y + coef[5];
        }
        return uv;
    }
}
