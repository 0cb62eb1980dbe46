package org.facefit.deform;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.factory.LinearSolverFactory_DDRM;
import org.ejml.interfaces.linsol.LinearSolverDense;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.junit.jupiter.api.Test;

/** The Laplacian deformer on a small bumpy grid, against an independent dense least-squares solve. */
class LaplacianDeformerTest {
    /** Sparse Cholesky of the normal equations versus dense QR of the overdetermined system. */
    static final double TOL_SOLVE = 1e-10;
    static final double TOL_EXACT = 1e-14;
    /** The bi-Laplacian may overshoot the handles slightly; on this grid it stays within 5 %. */
    static final double TOL_OVERSHOOT = 0.05;

    static final int N = 13; // grid N by N

    static Mesh grid() {
        double[] p = new double[3 * N * N];
        for (int j = 0; j < N; j++) {
            for (int i = 0; i < N; i++) {
                int v = j * N + i;
                p[3 * v] = i * 0.1;
                p[3 * v + 1] = j * 0.1;
                p[3 * v + 2] = 0.02 * Math.sin(i) * Math.cos(j);
            }
        }
        int[] t = new int[6 * (N - 1) * (N - 1)];
        int k = 0;
        for (int j = 0; j < N - 1; j++) {
            for (int i = 0; i < N - 1; i++) {
                int a = j * N + i, b = a + 1, c = a + N, d = c + 1;
                t[k++] = a; t[k++] = b; t[k++] = d;
                t[k++] = a; t[k++] = d; t[k++] = c;
            }
        }
        return Mesh.of(p, t);
    }

    static final int CENTRE = (N / 2) * N + N / 2;

    @Test
    void uniformSolutionEqualsDenseLeastSquares() {
        Mesh m = grid();
        MeshTopology topo = MeshTopology.of(m);
        RegionOfInterest roi = RegionOfInterest.rings(topo, new int[] {CENTRE}, 4);
        int[] handles = {CENTRE, CENTRE + 1};
        LaplacianDeformer d = new LaplacianDeformer(LaplacianDeformer.Weights.UNIFORM);
        d.precompute(m, topo, roi, handles);
        double[] targets = new double[6];
        for (int i = 0; i < 2; i++) System.arraycopy(m.positions(), 3 * handles[i], targets, 3 * i, 3);
        targets[2] += 0.1;
        targets[5] += 0.07;
        targets[0] += 0.02;
        double[] out = d.solve(targets);

        // independent: rows = region vertices, uniform Laplacian of the displacement, dense QR
        int[] region = roi.vertices();
        boolean[] fixed = new boolean[m.vertexCount()];
        for (int v : roi.fixed()) fixed[v] = true;
        int[] col = new int[m.vertexCount()];
        Arrays.fill(col, -1);
        int nf = 0;
        for (int v : region) if (!fixed[v] && v != handles[0] && v != handles[1]) col[v] = nf++;
        for (int k = 0; k < 3; k++) {
            double[] dh = {targets[k] - m.positions()[3 * handles[0] + k], targets[3 + k] - m.positions()[3 * handles[1] + k]};
            DMatrixRMaj a = new DMatrixRMaj(region.length, nf), b = new DMatrixRMaj(region.length, 1);
            for (int r = 0; r < region.length; r++) {
                int v = region[r];
                int deg = topo.degree(v);
                double[] terms = new double[m.vertexCount()];
                terms[v] += 1;
                for (int j = 0; j < deg; j++) terms[topo.neighbor(v, j)] -= 1.0 / deg;
                for (int u = 0; u < terms.length; u++) {
                    if (terms[u] == 0) continue;
                    if (col[u] >= 0) a.add(r, col[u], terms[u]);
                    else if (u == handles[0]) b.add(r, 0, -terms[u] * dh[0]);
                    else if (u == handles[1]) b.add(r, 0, -terms[u] * dh[1]);
                }
            }
            LinearSolverDense<DMatrixRMaj> qr = LinearSolverFactory_DDRM.leastSquares(region.length, nf);
            assertTrue(qr.setA(a));
            DMatrixRMaj x = new DMatrixRMaj(nf, 1);
            qr.solve(b, x);
            for (int v : region) {
                if (col[v] >= 0) assertEquals(m.positions()[3 * v + k] + x.get(col[v]), out[3 * v + k], TOL_SOLVE, "vertex " + v);
            }
        }
    }

    @Test
    void constraintsHoldAndNothingOvershoots() {
        for (LaplacianDeformer.Energy energy : LaplacianDeformer.Energy.values())
        for (LaplacianDeformer.Weights w : LaplacianDeformer.Weights.values()) {
            Mesh m = grid();
            MeshTopology topo = MeshTopology.of(m);
            RegionOfInterest roi = RegionOfInterest.rings(topo, new int[] {CENTRE}, 5);
            LaplacianDeformer d = new LaplacianDeformer(w).energy(energy);
            d.precompute(m, topo, roi, new int[] {CENTRE});
            double[] rest = m.positions().clone();
            double[] same = d.solve(Arrays.copyOfRange(rest, 3 * CENTRE, 3 * CENTRE + 3));
            for (int i = 0; i < rest.length; i++) assertEquals(rest[i], same[i], TOL_EXACT, "unchanged targets keep the mesh");
            double lift = 0.2;
            double[] out = d.solve(new double[] {rest[3 * CENTRE], rest[3 * CENTRE + 1], rest[3 * CENTRE + 2] + lift});
            assertEquals(rest[3 * CENTRE + 2] + lift, out[3 * CENTRE + 2], TOL_EXACT);
            for (int v : roi.fixed()) for (int k = 0; k < 3; k++) assertEquals(rest[3 * v + k], out[3 * v + k], TOL_EXACT);
            for (int v = 0; v < m.vertexCount(); v++) {
                double dz = out[3 * v + 2] - rest[3 * v + 2];
                if (!roi.contains(v)) assertEquals(0, dz, 0);
                assertTrue(Math.abs(dz) <= lift * (1 + TOL_OVERSHOOT), w + ": vertex " + v + " moved " + dz);
            }
            // the lift spreads: the first ring follows a good part of the way, monotone decay along a row
            double prev = lift;
            for (int i = 1; i <= 4; i++) {
                double dz = out[3 * (CENTRE + i) + 2] - rest[3 * (CENTRE + i) + 2];
                assertTrue(dz > 0 && dz < prev, w + ": decay at ring " + i + ": " + dz);
                prev = dz;
            }
        }
    }

    @Test
    void harmonicUniformIsTheMeanOfTheNeighbours() {
        Mesh m = grid();
        MeshTopology topo = MeshTopology.of(m);
        RegionOfInterest roi = RegionOfInterest.rings(topo, new int[] {CENTRE}, 4);
        LaplacianDeformer d = new LaplacianDeformer(LaplacianDeformer.Weights.UNIFORM).energy(LaplacianDeformer.Energy.HARMONIC);
        d.precompute(m, topo, roi, new int[] {CENTRE});
        double[] rest = m.positions().clone();
        double[] out = d.solve(new double[] {rest[3 * CENTRE] + 0.05, rest[3 * CENTRE + 1], rest[3 * CENTRE + 2] + 0.1});
        for (int v : roi.interior()) {
            if (v == CENTRE) continue;
            for (int k = 0; k < 3; k++) {
                double mean = 0;
                for (int j = 0; j < topo.degree(v); j++) mean += out[3 * topo.neighbor(v, j) + k] - rest[3 * topo.neighbor(v, j) + k];
                mean /= topo.degree(v);
                assertEquals(mean, out[3 * v + k] - rest[3 * v + k], TOL_SOLVE, "discrete harmonic at " + v);
            }
        }
    }

    @Test
    void ringsGeodesicAndEuclideanRegions() {
        Mesh m = grid();
        MeshTopology topo = MeshTopology.of(m);
        RegionOfInterest r1 = RegionOfInterest.rings(topo, new int[] {CENTRE}, 1);
        assertEquals(7, r1.size(), "a vertex of this grid has 6 neighbours");
        assertEquals(6, r1.fixed().length);
        RegionOfInterest g = RegionOfInterest.geodesic(m, topo, new int[] {CENTRE}, 0.15); // edges ≈ 0.1 (bumps add ≤ 10 %), two steps ≥ 0.2
        assertTrue(g.contains(CENTRE + 1) && g.contains(CENTRE + N) && !g.contains(CENTRE + 2));
        RegionOfInterest e = RegionOfInterest.euclidean(m, topo, new int[] {CENTRE}, 0.25);
        for (int v : e.vertices()) {
            double dx = m.x(v) - m.x(CENTRE), dy = m.y(v) - m.y(CENTRE), dz = m.z(v) - m.z(CENTRE);
            assertTrue(Math.sqrt(dx * dx + dy * dy + dz * dz) <= 0.25);
        }
        assertThrows(IllegalArgumentException.class, () -> RegionOfInterest.rings(topo, new int[0], 2));
        LaplacianDeformer d = new LaplacianDeformer();
        assertThrows(IllegalArgumentException.class, () -> d.precompute(m, topo, r1, new int[] {0}));
        assertThrows(IllegalStateException.class, () -> d.solve(new double[3]));
    }
}
