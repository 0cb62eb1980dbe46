package org.facefit.param.untangle;

import java.util.Arrays;
import java.util.stream.IntStream;
import org.ejml.data.DMatrixSparseCSC;
import org.facefit.linalg.MinimumDegree;
import org.facefit.linalg.Ordering;
import org.facefit.linalg.SparseSolver;

/**
 * Projected Newton for {@link FoldoverFreeEnergy} at a fixed ε: per triangle the 4 by 4 Hessian of
 * the energy density with respect to the Jacobian J is computed in closed form and projected onto the
 * positive semi-definite cone (eigenvalues clamped at {@link #EIGEN_FLOOR} times the largest; Teran,
 * Sifakis, Irving, Fedkiw 2005 "Robust quasistatic finite elements and flesh simulation" — the
 * per-element projection), mapped to the triangle's six UV unknowns by the constant {@code dJ/dU},
 * assembled into a sparse 2n by 2n matrix and factored by Cholesky ({@link SparseSolver}: our
 * minimum-degree ordering of the vertex graph, EJML with {@code FillReducing.NONE}). The step
 * {@code H p = −∇E} is then shortened by Armijo backtracking. A descent method on a smooth energy
 * (χ &gt; 0 for ε &gt; 0), so every ε of the schedule typically takes a handful of steps instead of the
 * hundreds of L-BFGS.
 *
 * <p>Calling order: construct once per energy (the sparsity pattern and the ordering are computed
 * there), then {@link #minimize} for each ε. Deterministic (sequential assembly in triangle order).
 */
final class ProjectedNewton {
    /** Eigenvalues of the per-triangle J-Hessian are clamped at this fraction of its largest (|·|). */
    static final double EIGEN_FLOOR = 1e-8;
    /** Diagonal shift, relative to the mean diagonal, that keeps the assembled matrix definite. */
    static final double SHIFT = 1e-10;
    /** Armijo sufficient-decrease constant. */
    static final double ARMIJO = 1e-4;
    /** Largest number of step halvings. */
    static final int MAX_BACKTRACKS = 40;
    /** Triangles per parallel chunk of {@link #assemble}. */
    static final int CHUNK = 1024;
    /** Time spent in assembly, factorization and solve, summed over every instance (ns; for benchmarks). */
    static long T_ASSEMBLE, T_FACTOR, T_SOLVE;

    private final FoldoverFreeEnergy energy;
    private final int n;                  // 2·unknowns
    private final DMatrixSparseCSC h;
    private final int[] slot;             // per triangle 36 slots into h.nz_values (−1: a fixed dof)
    private final double[] block;         // per triangle its 6 by 6 block (row-major), filled by assemble
    private final int[] diagSlot;
    private final int[] perm;
    private final SparseSolver solver = new SparseSolver();
    private boolean factoredOnce;
    private final double[] g, p, xNew, gNew;
    private int factorizations;

    ProjectedNewton(FoldoverFreeEnergy energy, int unknowns) {
        this.energy = energy;
        this.n = 2 * unknowns;
        int f = energy.w.length;
        int[] tris = energy.tris, var = energy.var;
        // pattern: all pairs of free dofs of every triangle
        long[] keys = new long[36 * f + n];
        int nk = 0;
        int[] dof = new int[6];
        for (int t = 0; t < f; t++) {
            localDofs(tris, var, t, dof);
            for (int a = 0; a < 6; a++) {
                if (dof[a] < 0) continue;
                for (int b = 0; b < 6; b++) if (dof[b] >= 0) keys[nk++] = (long) dof[b] * n + dof[a]; // column-major: col·n + row
            }
        }
        for (int i = 0; i < n; i++) keys[nk++] = (long) i * n + i;
        long[] k = Arrays.copyOf(keys, nk);
        Arrays.sort(k);
        int u = 0;
        for (int i = 0; i < k.length; i++) if (i == 0 || k[i] != k[i - 1]) k[u++] = k[i];
        k = Arrays.copyOf(k, u);
        h = new DMatrixSparseCSC(n, n, u);
        h.nz_length = u;
        for (int i = 0; i < u; i++) {
            int col = (int) (k[i] / n), row = (int) (k[i] % n);
            h.nz_rows[i] = row;
            h.col_idx[col + 1]++;
        }
        for (int c = 0; c < n; c++) h.col_idx[c + 1] += h.col_idx[c];
        h.indicesSorted = true;
        slot = new int[36 * f];
        block = new double[36 * f];
        for (int t = 0; t < f; t++) {
            localDofs(tris, var, t, dof);
            for (int a = 0; a < 6; a++) for (int b = 0; b < 6; b++) {
                slot[36 * t + 6 * a + b] = dof[a] >= 0 && dof[b] >= 0 ? Arrays.binarySearch(k, (long) dof[b] * n + dof[a]) : -1;
            }
        }
        diagSlot = new int[n];
        for (int i = 0; i < n; i++) diagSlot[i] = Arrays.binarySearch(k, (long) i * n + i);
        perm = vertexOrdering(k, unknowns);
        g = new double[n];
        p = new double[n];
        xNew = new double[n];
        gNew = new double[n];
    }

    private static void localDofs(int[] tris, int[] var, int t, int[] dof) {
        for (int q = 0; q < 3; q++) {
            int kv = var[tris[3 * t + q]];
            dof[2 * q] = kv < 0 ? -1 : 2 * kv;
            dof[2 * q + 1] = kv < 0 ? -1 : 2 * kv + 1;
        }
    }

    /** Minimum degree on the vertex graph, each vertex's (u, v) kept together. */
    private static int[] vertexOrdering(long[] keys, int unknowns) {
        int n2 = 2 * unknowns;
        long[] vk = new long[keys.length];
        int m = 0;
        for (long key : keys) {
            int col = (int) (key / n2), row = (int) (key % n2);
            vk[m++] = (long) (col / 2) * unknowns + row / 2;
        }
        vk = Arrays.copyOf(vk, m);
        Arrays.sort(vk);
        int u = 0;
        for (int i = 0; i < vk.length; i++) if (i == 0 || vk[i] != vk[i - 1]) vk[u++] = vk[i];
        DMatrixSparseCSC a = new DMatrixSparseCSC(unknowns, unknowns, u);
        a.nz_length = u;
        for (int i = 0; i < u; i++) {
            a.nz_rows[i] = (int) (vk[i] % unknowns);
            a.col_idx[(int) (vk[i] / unknowns) + 1]++;
            a.nz_values[i] = 1;
        }
        for (int c = 0; c < unknowns; c++) a.col_idx[c + 1] += a.col_idx[c];
        a.indicesSorted = true;
        Ordering md = new MinimumDegree();
        int[] pv = md.order(a);
        int[] p = new int[n2];
        for (int i = 0; i < unknowns; i++) { p[2 * i] = 2 * pv[i]; p[2 * i + 1] = 2 * pv[i] + 1; }
        return p;
    }

    /** Cholesky factorizations so far. */
    int factorizations() { return factorizations; }

    /** What {@link #minimize} did. */
    record Result(int iterations, double value) {}

    /**
     * Newton steps from {@code x} (in place) at the energy's current ε until the Newton decrement
     * {@code −∇Eᵀp / 2} falls below {@code relTol}·E, a step gains less than that, or
     * {@code maxIterations} steps.
     */
    Result minimize(double[] x, int maxIterations, double relTol) {
        double e = energy.evaluate(x, g);
        int it = 0;
        for (; it < maxIterations; it++) {
            long t0 = System.nanoTime();
            assemble(x);
            long t1 = System.nanoTime();
            factor();
            long t2 = System.nanoTime();
            for (int i = 0; i < n; i++) gNew[i] = -g[i];
            solver.solve(gNew, p);
            long t3 = System.nanoTime();
            T_ASSEMBLE += t1 - t0; T_FACTOR += t2 - t1; T_SOLVE += t3 - t2;
            double slope = 0;
            for (int i = 0; i < n; i++) slope += g[i] * p[i];
            if (!(slope < 0)) break;
            if (-slope / 2 < relTol * Math.abs(e)) { it++; break; }
            double step = 1, eNew = Double.NaN;
            boolean ok = false;
            for (int b = 0; b < MAX_BACKTRACKS; b++) {
                for (int i = 0; i < n; i++) xNew[i] = x[i] + step * p[i];
                eNew = energy.evaluate(xNew, gNew);
                if (Double.isFinite(eNew) && eNew <= e + ARMIJO * step * slope) { ok = true; break; }
                step *= 0.5;
            }
            if (!ok) break;
            System.arraycopy(xNew, 0, x, 0, n);
            System.arraycopy(gNew, 0, g, 0, n);
            double gain = e - eNew;
            e = eNew;
            if (gain <= relTol * Math.abs(e)) { it++; break; }
        }
        return new Result(it, e);
    }

    private void factor() {
        double mean = 0;
        for (int i = 0; i < n; i++) mean += h.nz_values[diagSlot[i]] / n;
        double shift = SHIFT * Math.max(mean, 1e-300);
        for (int attempt = 0; ; attempt++) {
            for (int i = 0; i < n; i++) h.nz_values[diagSlot[i]] += shift;
            try {
                if (!factoredOnce) { solver.precompute(h, perm, SparseSolver.Kind.SPD); factoredOnce = true; }
                else solver.refactor(h);
                factorizations++;
                return;
            } catch (IllegalStateException notDefinite) {
                if (attempt >= 20) throw notDefinite;
                shift *= 100;
            }
        }
    }

    /**
     * The projected Hessian at x into h's values: the triangles' 6 by 6 blocks computed in parallel
     * chunks ({@link #CHUNK} triangles, each block written to its own slice), then added in triangle
     * order, so the sum is the same whatever the thread count.
     */
    private void assemble(double[] x) {
        int f = energy.w.length;
        int chunks = (f + CHUNK - 1) / CHUNK;
        if (chunks > 1) IntStream.range(0, chunks).parallel().forEach(ch -> blocks(x, ch * CHUNK, Math.min(f, (ch + 1) * CHUNK)));
        else blocks(x, 0, f);
        Arrays.fill(h.nz_values, 0, h.nz_length, 0);
        for (int q = 0; q < slot.length; q++) {
            int sl = slot[q];
            if (sl >= 0) h.nz_values[sl] += block[q];
        }
    }

    /** The weighted, projected 6 by 6 Hessian blocks of triangles [from, to) into {@link #block}. */
    private void blocks(double[] x, int from, int to) {
        int[] tris = energy.tris;
        double[] gx = energy.gx, gy = energy.gy, w = energy.w;
        double eps = energy.epsilon(), eps2 = eps * eps, th = FoldoverFreeEnergy.THETA;
        double[] hj = new double[16], vecs = new double[16], vals = new double[4], b = new double[24], hb = new double[24];
        double[] jv = new double[4], dg = new double[4], gn = new double[4], chol = new double[16];
        for (int t = from; t < to; t++) {
            boolean any = false;
            for (int q = 0; q < 3; q++) any |= energy.var[tris[3 * t + q]] >= 0;
            if (!any) continue;
            energy.jacobian(x, t, jv);
            double a = jv[0], bb = jv[1], c = jv[2], d = jv[3];
            double det = a * d - bb * c;
            double root = Math.sqrt(eps2 + det * det);
            double chi = (det + root) / 2;
            double c1 = chi / root;                    // χ'
            double c2 = eps2 / (2 * root * root * root); // χ''
            double tr = a * a + bb * bb + c * c + d * d;
            double num = (1 - th) * tr + th * (det * det + 1);
            dg[0] = d; dg[1] = -c; dg[2] = -bb; dg[3] = a; // ∇D
            // ∇N = 2(1−θ) j + 2θ D ∇D;  ∇χ = χ' ∇D
            for (int i = 0; i < 4; i++) gn[i] = 2 * (1 - th) * jv[i] + 2 * th * det * dg[i];
            double inv = 1 / chi, inv2 = inv * inv, inv3 = inv2 * inv;
            // H = H_N/χ − (∇N∇χᵀ + ∇χ∇Nᵀ)/χ² + 2N∇χ∇χᵀ/χ³ − N H_χ/χ²,
            // H_N = 2(1−θ)I + 2θ(∇D∇Dᵀ + D H_D), H_χ = χ''∇D∇Dᵀ + χ' H_D
            double kdd = 2 * th * inv + 2 * num * c1 * c1 * inv3 - num * c2 * inv2; // coefficient of ∇D∇Dᵀ
            double khd = 2 * th * det * inv - num * c1 * inv2;                      // of H_D
            double kid = 2 * (1 - th) * inv;                                        // of I
            double kgn = -c1 * inv2;                                                // of ∇N∇Dᵀ + ∇D∇Nᵀ
            for (int i = 0; i < 4; i++) for (int j = i; j < 4; j++) {
                double v = kdd * dg[i] * dg[j] + kgn * (gn[i] * dg[j] + dg[i] * gn[j]) + (i == j ? kid : 0);
                if (i + j == 3) v += (i == 0 || i == 3) ? khd : -khd; // H_D: (a,d) +1, (b,c) −1
                hj[4 * i + j] = v;
                hj[4 * j + i] = v;
            }
            if (!positiveDefinite(hj, chol)) {
                Eigen4.symmetric(hj, vals, vecs);
                double top = 0;
                for (double l : vals) top = Math.max(top, Math.abs(l));
                double floor = EIGEN_FLOOR * top;
                for (int i = 0; i < 4; i++) vals[i] = Math.max(vals[i], floor);
                for (int i = 0; i < 4; i++) for (int j = 0; j < 4; j++) {
                    double sum = 0;
                    for (int k = 0; k < 4; k++) sum += vecs[4 * i + k] * vals[k] * vecs[4 * j + k];
                    hj[4 * i + j] = sum;
                }
            }
            // B: 4 by 6, column 2q = (gx, gy, 0, 0), 2q+1 = (0, 0, gx, gy)
            Arrays.fill(b, 0);
            for (int q = 0; q < 3; q++) {
                b[2 * q] = gx[3 * t + q]; b[6 + 2 * q] = gy[3 * t + q];
                b[12 + 2 * q + 1] = gx[3 * t + q]; b[18 + 2 * q + 1] = gy[3 * t + q];
            }
            for (int i = 0; i < 4; i++) for (int col = 0; col < 6; col++) {
                double s = 0;
                for (int k = 0; k < 4; k++) s += hj[4 * i + k] * b[6 * k + col];
                hb[6 * i + col] = s;
            }
            for (int r = 0; r < 6; r++) for (int col = 0; col < 6; col++) {
                int q = 36 * t + 6 * r + col;
                if (slot[q] < 0) continue;
                double s = 0;
                for (int k = 0; k < 4; k++) s += b[6 * k + r] * hb[6 * k + col];
                block[q] = w[t] * s;
            }
        }
    }

    /** Whether the symmetric 4 by 4 {@code m} is positive definite (Cholesky into {@code l}). */
    static boolean positiveDefinite(double[] m, double[] l) {
        double top = 0;
        for (int i = 0; i < 4; i++) top = Math.max(top, m[5 * i]);
        double floor = EIGEN_FLOOR * top;
        for (int j = 0; j < 4; j++) {
            double d = m[5 * j];
            for (int k = 0; k < j; k++) d -= l[4 * j + k] * l[4 * j + k];
            if (!(d > floor)) return false;
            double r = Math.sqrt(d);
            l[5 * j] = r;
            for (int i = j + 1; i < 4; i++) {
                double s = m[4 * i + j];
                for (int k = 0; k < j; k++) s -= l[4 * i + k] * l[4 * j + k];
                l[4 * i + j] = s / r;
            }
        }
        return true;
    }
}
