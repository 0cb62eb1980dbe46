package org.facefit.param;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.mesh.Subdivision;
import org.junit.jupiter.api.Test;

class HoleTriangulationTest {
    static final double TOL_AREA = 1e-12;

    /** A thin, non-convex slit (a "mouth" with a bent upper lip) tilted out of the xy plane. */
    static double[] slit(int n) {
        double[] p = new double[3 * 2 * n];
        for (int k = 0; k < n; k++) { // upper chain left→right, then lower chain right→left
            double x = -0.95 + 1.9 * k / (n - 1);
            double up = 0.1 * (1 - x * x) - 0.05 * Math.exp(-20 * x * x); // dent in the middle: non-convex
            double lo = -0.1 * (1 - x * x);
            set(p, k, x, up);
            set(p, 2 * n - 1 - k, x, lo);
        }
        return p;
    }

    static void set(double[] p, int i, double x, double y) {
        // tilted by 30° about the x axis
        p[3 * i] = x; p[3 * i + 1] = y * Math.cos(0.5); p[3 * i + 2] = y * Math.sin(0.5);
    }

    @Test
    void fillsASimpleLoopWithNMinus2TrianglesCoveringItsArea() {
        int n = 12;
        double[] p = slit(n);
        int[] loop = new int[2 * n];
        for (int k = 0; k < loop.length; k++) loop[k] = loop.length - 1 - k; // counter-clockwise in the xy view
        int[] t = HoleTriangulation.fill(p, loop);
        assertEquals(3 * (loop.length - 2), t.length);
        // every loop edge once, reversed; the polygon's (planar, untilted) area equals the triangles' total
        Map<Long, Integer> edges = new HashMap<>();
        double area = 0;
        for (int i = 0; i < t.length; i += 3) {
            double a = signedXyArea(p, t[i], t[i + 1], t[i + 2]);
            assertTrue(a < 0, "triangle " + i / 3 + " must run against the (counter-clockwise) loop");
            area += a;
            for (int j = 0; j < 3; j++) edges.merge(((long) t[i + j] << 32) | t[i + (j + 1) % 3], 1, Integer::sum);
        }
        double poly = 0;
        for (int k = 0; k < loop.length; k++) {
            int a = loop[k], b = loop[(k + 1) % loop.length];
            poly += (p[3 * a] * p[3 * b + 1] - p[3 * b] * p[3 * a + 1]) / 2;
            assertEquals(1, edges.getOrDefault(((long) b << 32) | a, 0), "loop edge " + a + "→" + b + " reversed once");
        }
        assertEquals(-poly, area, TOL_AREA);
    }

    static double signedXyArea(double[] p, int a, int b, int c) {
        return ((p[3 * b] - p[3 * a]) * (p[3 * c + 1] - p[3 * a + 1]) - (p[3 * b + 1] - p[3 * a + 1]) * (p[3 * c] - p[3 * a])) / 2;
    }

    /**
     * The incremental ear clipping chooses the same ear at every step as a full rescan of all ears
     * (kept below as the reference): the same triangles in the same order, on noisy non-convex
     * polygons (many reflex vertices, both in and out of the xy plane), a regular polygon (ears of
     * nearly equal quality: the tie rule) and the holes of the head Loop-subdivided twice.
     */
    @Test
    void sameTrianglesAsAFullRescanOfTheEars() {
        Random rnd = new Random(16);
        for (int trial = 0; trial < 40; trial++) {
            int n = 3 + rnd.nextInt(trial < 20 ? 20 : 200);
            double[] p = new double[3 * n];
            double tilt = rnd.nextDouble() * 3;
            for (int k = 0; k < n; k++) {
                double a = 2 * Math.PI * k / n, r = trial % 10 == 0 ? 1 : 0.4 + 0.6 * rnd.nextDouble();
                double x = r * Math.cos(a), y = r * Math.sin(a);
                p[3 * k] = x; p[3 * k + 1] = y * Math.cos(tilt); p[3 * k + 2] = y * Math.sin(tilt);
            }
            int[] loop = new int[n];
            for (int k = 0; k < n; k++) loop[k] = (k + trial) % n;
            assertArrayEquals(rescanFill(p, loop), HoleTriangulation.fill(p, loop), "trial " + trial + ", " + n + " vertices");
        }
        Mesh head = Subdivision.loop(EmbeddedData.genericHead(), 2);
        for (int[] l : MeshTopology.of(head).boundaryLoops()) {
            int[] reversed = new int[l.length];
            for (int k = 0; k < l.length; k++) reversed[k] = l[l.length - 1 - k];
            for (int[] loop : List.of(l, reversed)) {
                int[] expected;
                try {
                    expected = rescanFill(head.positions(), loop);
                } catch (IllegalArgumentException notSimple) {
                    assertEquals(notSimple.getMessage(), assertThrows(IllegalArgumentException.class,
                            () -> HoleTriangulation.fill(head.positions(), loop)).getMessage());
                    continue;
                }
                assertArrayEquals(expected, HoleTriangulation.fill(head.positions(), loop), "head loop of " + loop.length);
            }
        }
    }

    /** Ear clipping by a full rescan of the remaining vertices at every step: O(n³), the definition. */
    static int[] rescanFill(double[] positions, int[] loop) {
        int n = loop.length;
        double nx = 0, ny = 0, nz = 0, cx = 0, cy = 0, cz = 0;
        for (int k = 0; k < n; k++) {
            int a = 3 * loop[k], b = 3 * loop[(k + 1) % n];
            nx += (positions[a + 1] - positions[b + 1]) * (positions[a + 2] + positions[b + 2]);
            ny += (positions[a + 2] - positions[b + 2]) * (positions[a] + positions[b]);
            nz += (positions[a] - positions[b]) * (positions[a + 1] + positions[b + 1]);
            cx += positions[a]; cy += positions[a + 1]; cz += positions[a + 2];
        }
        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
        nx /= len; ny /= len; nz /= len;
        double ax = Math.abs(nx) < 0.9 ? 1 : 0, ay = ax == 1 ? 0 : 1;
        double e1x = ay * nz, e1y = -ax * nz, e1z = ax * ny - ay * nx;
        double l1 = Math.sqrt(e1x * e1x + e1y * e1y + e1z * e1z);
        e1x /= l1; e1y /= l1; e1z /= l1;
        double e2x = ny * e1z - nz * e1y, e2y = nz * e1x - nx * e1z, e2z = nx * e1y - ny * e1x;
        double[] px = new double[n], py = new double[n];
        for (int k = 0; k < n; k++) {
            int a = 3 * loop[k];
            double dx = positions[a] - cx / n, dy = positions[a + 1] - cy / n, dz = positions[a + 2] - cz / n;
            px[k] = dx * e1x + dy * e1y + dz * e1z;
            py[k] = dx * e2x + dy * e2y + dz * e2z;
        }
        List<Integer> idx = new ArrayList<>();
        for (int k = 0; k < n; k++) idx.add(k);
        int[] out = new int[3 * (n - 2)];
        int w = 0;
        while (idx.size() > 3) {
            int m = idx.size(), best = -1;
            double bestQ = Double.NEGATIVE_INFINITY;
            for (int i = 0; i < m; i++) {
                int p = idx.get((i + m - 1) % m), c = idx.get(i), q = idx.get((i + 1) % m);
                double cross = (px[c] - px[p]) * (py[q] - py[p]) - (py[c] - py[p]) * (px[q] - px[p]);
                if (cross <= 0) continue;
                boolean empty = true;
                for (int j = 0; j < m && empty; j++) {
                    int r = idx.get(j);
                    if (r != p && r != c && r != q) empty = !inTriangle(px, py, p, c, q, r);
                }
                if (!empty) continue;
                double qual = Math.min(angle(px, py, q, p, c), Math.min(angle(px, py, p, c, q), angle(px, py, c, q, p)));
                if (qual > bestQ) { bestQ = qual; best = i; }
            }
            if (best < 0) throw new IllegalArgumentException("hole loop of " + n + " vertices is not a simple polygon in its plane");
            int p = idx.get((best + m - 1) % m), c = idx.get(best), q = idx.get((best + 1) % m);
            out[w++] = loop[q]; out[w++] = loop[c]; out[w++] = loop[p];
            idx.remove(best);
        }
        out[w++] = loop[idx.get(2)]; out[w++] = loop[idx.get(1)]; out[w] = loop[idx.get(0)];
        return out;
    }

    static boolean inTriangle(double[] x, double[] y, int a, int b, int c, int r) {
        double d1 = (x[b] - x[a]) * (y[r] - y[a]) - (y[b] - y[a]) * (x[r] - x[a]);
        double d2 = (x[c] - x[b]) * (y[r] - y[b]) - (y[c] - y[b]) * (x[r] - x[b]);
        double d3 = (x[a] - x[c]) * (y[r] - y[c]) - (y[a] - y[c]) * (x[r] - x[c]);
        return d1 >= 0 && d2 >= 0 && d3 >= 0;
    }

    static double angle(double[] x, double[] y, int p, int c, int q) {
        double ux = x[p] - x[c], uy = y[p] - y[c], vx = x[q] - x[c], vy = y[q] - y[c];
        return Math.abs(Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy));
    }
}
