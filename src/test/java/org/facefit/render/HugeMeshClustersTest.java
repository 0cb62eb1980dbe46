package org.facefit.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.api.Test;

/**
 * Meshes beyond 2^20 triangles (a 10^6-vertex scan) are clustered like small ones: every triangle in
 * exactly one cluster; and a texture beyond the GPU's side limit is resampled, not refused.
 */
class HugeMeshClustersTest {
    /** A flat n × n vertex grid: 2 (n − 1)^2 triangles. */
    static float[] gridPositions(int n) {
        float[] p = new float[3 * n * n];
        for (int j = 0; j < n; j++) for (int i = 0; i < n; i++) {
            int v = j * n + i;
            p[3 * v] = i / (float) n;
            p[3 * v + 1] = j / (float) n;
            p[3 * v + 2] = (float) (0.01 * Math.sin(i * 0.1) * Math.cos(j * 0.1));
        }
        return p;
    }

    static int[] gridTriangles(int n) {
        int[] t = new int[6 * (n - 1) * (n - 1)];
        int k = 0;
        for (int j = 0; j < n - 1; j++) for (int i = 0; i < n - 1; i++) {
            int a = j * n + i;
            t[k++] = a; t[k++] = a + 1; t[k++] = a + n;
            t[k++] = a + 1; t[k++] = a + n + 1; t[k++] = a + n;
        }
        return t;
    }

    @Test
    void moreThanTwoToTheTwentyTrianglesAreClusteredEachOnce() {
        int n = 760; // 2 * 759^2 = 1,152,162 triangles > 2^20
        int[] tri = gridTriangles(n);
        int f = tri.length / 3;
        assertTrue(f > 1 << 20, "beyond the old limit: " + f);
        SurfaceClusters c = new SurfaceClusters(tri, gridPositions(n), null);
        assertTrue(c.clusterCount() > 1);
        assertEquals(tri.length, c.indices.length, "every triangle kept");
        // every input triangle appears exactly once (compare sorted corner triples as keys)
        long[] in = keys(tri), out = keys(c.indices);
        Arrays.sort(in);
        Arrays.sort(out);
        assertArrayEquals(in, out);
        assertEquals(1, c.loopCount(), "the grid's one boundary loop");
    }

    private static long[] keys(int[] t) {
        long[] k = new long[t.length / 3];
        for (int i = 0; i < k.length; i++) {
            int[] c = {t[3 * i], t[3 * i + 1], t[3 * i + 2]};
            Arrays.sort(c);
            k[i] = ((long) c[0] << 42) ^ ((long) c[1] << 21) ^ c[2];
        }
        return k;
    }

    @Test
    void wideTextureIsResampledToTheLimitKeepingItsEnds() {
        int w = 65535, h = 1;
        int[] argb = new int[w];
        for (int x = 0; x < w; x++) argb[x] = x < w / 2 ? 0xFFFF0000 : 0xFF0000FF;
        int[] r = GlUploads.resample(argb, w, h, 16384, 1);
        assertEquals(16384, r.length);
        assertEquals(0xFFFF0000, r[0]);
        assertEquals(0xFF0000FF, r[16383]);
        assertEquals(0xFFFF0000, r[8191 - 2]);
        assertEquals(0xFF0000FF, r[8192 + 2]);
    }
}
