package org.facefit.correspond;

import org.facefit.mesh.Mesh;

/** Small planar test meshes with known geometry. */
final class GridMeshes {
    private GridMeshes() {
    }

    /**
     * An n by n grid of unit squares in the plane z = 0, vertex (i, j) at (i, j, 0) with id j·(n+1)+i,
     * each square split by its (i, j)–(i+1, j+1) diagonal; counter-clockwise seen from +z.
     */
    static Mesh grid(int n) {
        double[] p = new double[3 * (n + 1) * (n + 1)];
        for (int j = 0; j <= n; j++) for (int i = 0; i <= n; i++) {
            int v = id(n, i, j);
            p[3 * v] = i;
            p[3 * v + 1] = j;
        }
        int[] t = new int[6 * n * n];
        int k = 0;
        for (int j = 0; j < n; j++) for (int i = 0; i < n; i++) {
            int a = id(n, i, j), b = id(n, i + 1, j), c = id(n, i + 1, j + 1), d = id(n, i, j + 1);
            t[k++] = a; t[k++] = b; t[k++] = c;
            t[k++] = a; t[k++] = c; t[k++] = d;
        }
        return Mesh.of(p, t);
    }

    static int id(int n, int i, int j) {
        return j * (n + 1) + i;
    }
}
