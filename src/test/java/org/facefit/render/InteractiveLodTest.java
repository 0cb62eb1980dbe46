package org.facefit.render;

import static org.junit.jupiter.api.Assertions.*;

import java.util.HashSet;
import java.util.Set;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.junit.jupiter.api.Test;

/** {@link InteractiveLod}: the coarse list of the 51k head, without a display. */
class InteractiveLodTest {
    static final int TARGET = 30_000;
    /** The grid is sized from the surface area; the count lands within this factor of the target. */
    static final double COUNT_FACTOR = 1.6;
    /** A grid cell of ≈0.02 dm on a 2 dm head keeps the surface area within this fraction. */
    static final double TOL_AREA = 0.08;
    /** Area-weighted mean of dot(coarse normal, full normal at the same corner vertex): the winding is kept. */
    static final double MIN_MEAN_NORMAL_AGREEMENT = 0.9;

    @Test
    void coarseTrianglesUseTheSameVerticesKeepTheSurfaceAndItsWinding() {
        Mesh m = Subdivision.loop(EmbeddedData.genericHead(), 2);
        IndexedLayout l = IndexedLayout.of(m, null);
        float[] p = l.positions(m, null);
        int[] coarse = InteractiveLod.decimate(l.indices, p, TARGET);
        int f = coarse.length / 3;
        assertTrue(f > TARGET / COUNT_FACTOR && f < TARGET * COUNT_FACTOR, f + " triangles for a target of " + TARGET);
        Set<String> seen = new HashSet<>();
        for (int t = 0; t < f; t++) {
            int a = coarse[3 * t], b = coarse[3 * t + 1], c = coarse[3 * t + 2];
            assertTrue(a >= 0 && b >= 0 && c >= 0 && 3 * Math.max(a, Math.max(b, c)) < p.length, "valid GL vertices");
            assertTrue(a != b && b != c && a != c, "no degenerate triangle");
            int lo = Math.min(a, Math.min(b, c));
            String key = lo == a ? a + "," + b + "," + c : lo == b ? b + "," + c + "," + a : c + "," + a + "," + b;
            assertTrue(seen.add(key), "no triangle twice");
        }
        double full = area(l.indices, p), lod = area(coarse, p);
        assertEquals(full, lod, TOL_AREA * full, "surface area");
        double[] vn = vertexNormals(l.indices, p);
        double agree = 0, total = 0;
        for (int t = 0; t < f; t++) {
            double[] n = normal(coarse, p, t);
            double w = n[3];
            int a = 3 * coarse[3 * t];
            double len = Math.sqrt(vn[a] * vn[a] + vn[a + 1] * vn[a + 1] + vn[a + 2] * vn[a + 2]);
            agree += w * (n[0] * vn[a] + n[1] * vn[a + 1] + n[2] * vn[a + 2]) / len;
            total += w;
        }
        assertTrue(agree / total > MIN_MEAN_NORMAL_AGREEMENT, "mean normal agreement " + agree / total);
    }

    @Test
    void theOpenBoundaryKeepsEveryEdgeWhenMarkedExact() {
        Mesh m = Subdivision.loop(EmbeddedData.genericHead(), 2);
        IndexedLayout l = IndexedLayout.of(m, null);
        float[] p = l.positions(m, null);
        boolean[] exact = InteractiveLod.boundaryVertices(l);
        int[][] loops = BoundaryLoops.of(l.indices, l.vertexOf, l.vertexCount());
        Set<Long> coarseEdges = edges(InteractiveLod.decimate(l.indices, p, TARGET, exact), l.vertexOf);
        Set<Long> plainEdges = edges(InteractiveLod.decimate(l.indices, p, TARGET), l.vertexOf);
        int boundaryEdges = 0, keptPlain = 0;
        for (long e : boundaryEdges(l.indices, l.vertexOf)) {
            boundaryEdges++;
            assertTrue(coarseEdges.contains(e), "boundary edge " + (e >> 32) + "–" + (int) e + " kept");
            if (plainEdges.contains(e)) keptPlain++;
        }
        assertTrue(loops.length >= 3 && boundaryEdges > 300, loops.length + " loops, " + boundaryEdges + " boundary edges");
        assertTrue(keptPlain < boundaryEdges, "without the exact vertices some boundary edges are lost (" + keptPlain + " of " + boundaryEdges + " kept): the test can fail");
    }

    /** Undirected edges of a triangle list between mesh vertices (GL vertices mapped by vertexOf), as (min << 32 | max). */
    private static Set<Long> edges(int[] ix, int[] vertexOf) {
        Set<Long> out = new HashSet<>();
        for (int t = 0; t < ix.length / 3; t++) {
            for (int k = 0; k < 3; k++) {
                int a = vertexOf[ix[3 * t + k]], b = vertexOf[ix[3 * t + (k + 1) % 3]];
                out.add((long) Math.min(a, b) << 32 | Math.max(a, b));
            }
        }
        return out;
    }

    /** Edges of one triangle only, between mesh vertices (a UV seam is no boundary). */
    private static Set<Long> boundaryEdges(int[] ix, int[] vertexOf) {
        java.util.Map<Long, Integer> uses = new java.util.HashMap<>();
        for (int t = 0; t < ix.length / 3; t++) {
            for (int k = 0; k < 3; k++) {
                int a = vertexOf[ix[3 * t + k]], b = vertexOf[ix[3 * t + (k + 1) % 3]];
                uses.merge((long) Math.min(a, b) << 32 | Math.max(a, b), 1, Integer::sum);
            }
        }
        Set<Long> out = new HashSet<>();
        uses.forEach((e, c) -> { if (c == 1) out.add(e); });
        return out;
    }

    @Test
    void aTargetAboveTheMeshKeepsItWhole() {
        Mesh m = EmbeddedData.genericHead();
        IndexedLayout l = IndexedLayout.of(m, null);
        assertArrayEquals(l.indices, InteractiveLod.decimate(l.indices, l.positions(m, null), m.triangleCount() + 1));
    }

    private static double area(int[] ix, float[] p) {
        double s = 0;
        for (int t = 0; t < ix.length / 3; t++) s += normal(ix, p, t)[3];
        return s;
    }

    private static double[] vertexNormals(int[] ix, float[] p) {
        double[] vn = new double[p.length];
        for (int t = 0; t < ix.length / 3; t++) {
            double[] n = normal(ix, p, t);
            for (int k = 0; k < 3; k++) for (int d = 0; d < 3; d++) vn[3 * ix[3 * t + k] + d] += n[d] * n[3];
        }
        return vn;
    }

    /** Unit normal and area of triangle t. */
    private static double[] normal(int[] ix, float[] p, int t) {
        int a = 3 * ix[3 * t], b = 3 * ix[3 * t + 1], c = 3 * ix[3 * t + 2];
        double ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
        double vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
        return len > 0 ? new double[] {nx / len, ny / len, nz / len, len / 2} : new double[] {0, 0, 0, 0};
    }
}
