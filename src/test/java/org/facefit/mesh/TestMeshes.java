package org.facefit.mesh;

/** Small hand-made meshes for the mesh-core tests. */
final class TestMeshes {
    private TestMeshes() {
    }

    /** A regular-ish tetrahedron, counter-clockwise seen from outside (positive volume). */
    static Mesh tetrahedron() {
        double[] x = {1, 1, 1, -1, -1, 1, -1, 1, -1, 1, -1, -1};
        int[] t = {0, 1, 3, 0, 3, 2, 0, 2, 1, 1, 2, 3};
        return Mesh.of(x, t);
    }

    /** An octahedron with unit vertices, outward. */
    static Mesh octahedron() {
        double[] x = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
        int[] t = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
        return Mesh.of(x, t);
    }

    /**
     * An open n by n vertex grid in the plane z = 0 over [0, n−1]², two triangles per cell,
     * counter-clockwise seen from +z, with per-vertex UVs (x, y)/(n−1).
     */
    static Mesh grid(int n) {
        double[] x = new double[3 * n * n];
        double[] uv = new double[2 * n * n];
        for (int j = 0; j < n; j++) {
            for (int i = 0; i < n; i++) {
                int v = j * n + i;
                x[3 * v] = i;
                x[3 * v + 1] = j;
                uv[2 * v] = i / (double) (n - 1);
                uv[2 * v + 1] = j / (double) (n - 1);
            }
        }
        int[] t = new int[6 * (n - 1) * (n - 1)];
        int k = 0;
        for (int j = 0; j + 1 < n; j++) {
            for (int i = 0; i + 1 < n; i++) {
                int a = j * n + i, b = a + 1, c = a + n, d = c + 1;
                t[k++] = a; t[k++] = b; t[k++] = d;
                t[k++] = a; t[k++] = d; t[k++] = c;
            }
        }
        return Mesh.builder(x, t).texCoords(uv, null).build();
    }

    /** Two triangles sharing only vertex 0: a bow-tie. */
    static Mesh bowTie() {
        double[] x = {0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0};
        int[] t = {0, 1, 2, 0, 3, 4};
        return Mesh.of(x, t);
    }

    /**
     * A Möbius strip of {@code n} quads (2n triangles): a band whose ends are glued with a half
     * twist, so no orientation is consistent.
     */
    static Mesh moebius(int n) {
        double[] x = new double[3 * 2 * n];
        for (int i = 0; i < n; i++) {
            double phi = 2 * Math.PI * i / n, half = phi / 2;
            for (int s = 0; s < 2; s++) {
                double w = s == 0 ? -0.3 : 0.3;
                double r = 1 + w * Math.cos(half);
                int v = 2 * i + s;
                x[3 * v] = r * Math.cos(phi);
                x[3 * v + 1] = r * Math.sin(phi);
                x[3 * v + 2] = w * Math.sin(half);
            }
        }
        int[] t = new int[6 * n];
        for (int i = 0; i < n; i++) {
            int a = 2 * i, b = 2 * i + 1;
            int c, d;
            if (i + 1 < n) { c = 2 * (i + 1); d = c + 1; } else { c = 1; d = 0; } // the half twist swaps sides
            t[6 * i] = a; t[6 * i + 1] = c; t[6 * i + 2] = b;
            t[6 * i + 3] = b; t[6 * i + 4] = c; t[6 * i + 5] = d;
        }
        return Mesh.of(x, t);
    }

    /** Flips triangle t of a copy of the mesh (swaps its corners 1 and 2). */
    static Mesh flipped(Mesh m, int... which) {
        int[] t = m.triangles().clone();
        for (int w : which) { int s = t[3 * w + 1]; t[3 * w + 1] = t[3 * w + 2]; t[3 * w + 2] = s; }
        return Mesh.of(m.positions().clone(), t);
    }
}
