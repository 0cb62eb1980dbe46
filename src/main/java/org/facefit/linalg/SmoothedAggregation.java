package org.facefit.linalg;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Smoothed-aggregation algebraic multigrid (Vaněk, Mandel and Brezina 1996) for the sparse
 * M-matrices of convex-combination maps, as a preconditioner: levels built from the matrix alone
 * (no mesh hierarchy needed), applied as one V-cycle.
 *
 * <p>Level l + 1 has one unknown per {@link Aggregation aggregate} of level l; the tentative
 * prolongator maps an aggregate's value to its members (the constants, the null space of the
 * rows of a convex combination), and is smoothed by one damped Jacobi step,
 * {@code P = (I − ω D⁻¹A) P̂} with {@code ω = 4 / (3 ρ)} and ρ bounded by Gershgorin's theorem
 * (§4 of the paper). The restriction is Pᵀ and the coarse matrix {@code Pᵀ A P} (Galerkin). The
 * V-cycle smooths by one forward Gauss–Seidel sweep before the coarse correction and one backward
 * sweep after it, and solves the coarsest level (at most {@link #COARSEST} unknowns) by dense LU.
 * The hierarchy is immutable: threads share it, each with its own {@link Cycle}.
 */
final class SmoothedAggregation {
    /** Strength threshold θ of {@link Aggregation} (Vaněk et al.'s ε). */
    static final double THETA = 0.08;
    /** The coarsest level has at most this many unknowns. */
    static final int COARSEST = 256;
    private static final int MAX_LEVELS = 12;

    private final CsrMatrix[] a, p, r;
    private final double[][] invDiag;
    private final int[][] diagPos;
    private final DenseLu coarsest;

    private SmoothedAggregation(List<CsrMatrix> a, List<CsrMatrix> p, List<CsrMatrix> r, List<double[]> invDiag, DenseLu coarsest) {
        this.a = a.toArray(new CsrMatrix[0]);
        this.p = p.toArray(new CsrMatrix[0]);
        this.r = r.toArray(new CsrMatrix[0]);
        this.invDiag = invDiag.toArray(new double[0][]);
        this.diagPos = new int[this.a.length][];
        for (int l = 0; l < this.a.length; l++) diagPos[l] = diagonalPositions(this.a[l]);
        this.coarsest = coarsest;
    }

    /**
     * The hierarchy of a square matrix with a nonzero diagonal.
     *
     * @throws IllegalStateException if a diagonal entry is zero or the coarsest level is singular
     */
    static SmoothedAggregation of(CsrMatrix fine) {
        List<CsrMatrix> as = new ArrayList<>(), ps = new ArrayList<>(), rs = new ArrayList<>();
        List<double[]> inv = new ArrayList<>();
        CsrMatrix cur = fine;
        while (true) {
            double[] diag = diagonal(cur);
            double[] id = new double[diag.length];
            for (int i = 0; i < diag.length; i++) id[i] = 1 / diag[i];
            as.add(cur);
            inv.add(id);
            if (cur.rows <= COARSEST || as.size() == MAX_LEVELS) break;
            CsrMatrix tr = cur.transpose();
            Aggregation agg = Aggregation.of(cur, tr, diag, THETA);
            if (agg.count > 0.8 * cur.rows) break;
            CsrMatrix pl = prolongator(cur, id, agg);
            CsrMatrix rl = pl.transpose();
            ps.add(pl);
            rs.add(rl);
            cur = rl.times(cur.times(pl));
        }
        return new SmoothedAggregation(as, ps, rs, inv, DenseLu.of(cur));
    }

    /** Where each row's diagonal entry is stored (the columns of a row are sorted, so the lower part comes before it). */
    private static int[] diagonalPositions(CsrMatrix m) {
        int[] d = new int[m.rows];
        for (int i = 0; i < m.rows; i++) {
            d[i] = -1;
            for (int q = m.start[i]; q < m.start[i + 1]; q++) if (m.col[q] == i) d[i] = q;
            if (d[i] < 0) throw new IllegalStateException("no diagonal entry in row " + i);
        }
        return d;
    }

    private static double[] diagonal(CsrMatrix m) {
        double[] d = new double[m.rows];
        for (int i = 0; i < m.rows; i++) {
            for (int q = m.start[i]; q < m.start[i + 1]; q++) if (m.col[q] == i) d[i] += m.val[q];
            if (d[i] == 0 || !Double.isFinite(d[i])) throw new IllegalStateException("zero diagonal in row " + i);
        }
        return d;
    }

    /**
     * {@code P = (I − ω D⁻¹A) P̂}: row i holds 1 − ω·(its row's sum over its own aggregate)/a_ii at agg(i),
     * and −ω·(the sum over each other aggregate)/a_ii there.
     */
    private static CsrMatrix prolongator(CsrMatrix m, double[] invDiag, Aggregation agg) {
        int n = m.rows;
        double rho = 0;
        for (int i = 0; i < n; i++) {
            double s = 0;
            for (int q = m.start[i]; q < m.start[i + 1]; q++) s += Math.abs(m.val[q]);
            rho = Math.max(rho, s * Math.abs(invDiag[i]));
        }
        double omega = 4 / (3 * rho);
        int[] start = new int[n + 1], col = new int[m.nonZeros() + n];
        double[] val = new double[col.length];
        int[] mark = new int[agg.count];
        Arrays.fill(mark, -1);
        int nz = 0;
        for (int i = 0; i < n; i++) {
            int rowStart = nz;
            double f = -omega * invDiag[i];
            mark[agg.of[i]] = nz;
            col[nz] = agg.of[i];
            val[nz++] = 1;
            for (int q = m.start[i]; q < m.start[i + 1]; q++) {
                int c = agg.of[m.col[q]];
                if (mark[c] < rowStart) { mark[c] = nz; col[nz] = c; val[nz++] = 0; }
                val[mark[c]] += f * m.val[q];
            }
            sortRow(col, val, rowStart, nz);
            start[i + 1] = nz;
        }
        return new CsrMatrix(n, agg.count, start, Arrays.copyOf(col, nz), Arrays.copyOf(val, nz));
    }

    private static void sortRow(int[] col, double[] val, int from, int to) {
        for (int a = from + 1; a < to; a++) {
            int c = col[a];
            double v = val[a];
            int b = a - 1;
            while (b >= from && col[b] > c) { col[b + 1] = col[b]; val[b + 1] = val[b]; b--; }
            col[b + 1] = c;
            val[b + 1] = v;
        }
    }

    /** Number of levels, the finest included. */
    int levels() { return a.length; }

    /** Unknowns of level l. */
    int size(int l) { return a[l].rows; }

    /** Stored entries of every level's matrix over those of the finest (the operator complexity). */
    double operatorComplexity() {
        long s = 0;
        for (CsrMatrix m : a) s += m.nonZeros();
        return (double) s / a[0].nonZeros();
    }

    /** The finest matrix. */
    CsrMatrix fine() { return a[0]; }

    /** A new workspace for V-cycles on one thread. */
    Cycle cycle() { return new Cycle(); }

    /** One thread's vectors for the V-cycle. */
    final class Cycle {
        private final double[][] x, b, res;

        private Cycle() {
            int levels = a.length;
            x = new double[levels][];
            b = new double[levels][];
            res = new double[levels][];
            for (int l = 0; l < levels; l++) {
                x[l] = new double[a[l].rows];
                b[l] = new double[a[l].rows];
                res[l] = new double[a[l].rows];
            }
        }

        /** {@code z = M⁻¹ v}: one V-cycle from zero for the right-hand side v (v is not modified). */
        void apply(double[] v, double[] z) {
            System.arraycopy(v, 0, b[0], 0, v.length);
            level(0);
            System.arraycopy(x[0], 0, z, 0, z.length);
        }

        /** x[l] ≈ A_l⁻¹ b[l] from zero: smooth, correct from level l + 1, smooth. */
        private void level(int l) {
            int last = a.length - 1;
            if (l == last) {
                System.arraycopy(b[last], 0, x[last], 0, x[last].length);
                coarsest.solve(x[last]);
                return;
            }
            forwardFromZero(a[l], diagPos[l], invDiag[l], b[l], x[l], res[l]);
            r[l].multiply(res[l], b[l + 1]);
            level(l + 1);
            p[l].multiplyAdd(x[l + 1], x[l]);
            backward(a[l], invDiag[l], b[l], x[l]);
        }
    }

    /**
     * One forward Gauss–Seidel sweep on {@code A x = b} from x = 0, and its residual {@code r = b − A x}.
     * From zero, row i of the sweep needs only the entries left of the diagonal (the others meet
     * zeros), and sets {@code a_ii x_i = b_i − Σ_{j<i} a_ij x_j}; so the residual of row i is what
     * the entries right of the diagonal contribute, {@code −Σ_{j>i} a_ij x_j}: together one pass
     * over A instead of two.
     */
    private static void forwardFromZero(CsrMatrix m, int[] diagPos, double[] invDiag, double[] b, double[] x, double[] r) {
        int[] st = m.start, col = m.col;
        double[] val = m.val;
        for (int i = 0; i < m.rows; i++) {
            double s = b[i];
            for (int q = st[i]; q < diagPos[i]; q++) s -= val[q] * x[col[q]];
            x[i] = s * invDiag[i];
        }
        for (int i = 0; i < m.rows; i++) {
            double s = 0;
            for (int q = diagPos[i] + 1; q < st[i + 1]; q++) s -= val[q] * x[col[q]];
            r[i] = s;
        }
    }

    /** One backward Gauss–Seidel sweep on {@code A x = b}. */
    private static void backward(CsrMatrix m, double[] invDiag, double[] b, double[] x) {
        int[] st = m.start, col = m.col;
        double[] val = m.val;
        for (int i = m.rows - 1; i >= 0; i--) {
            double s = b[i];
            for (int q = st[i]; q < st[i + 1]; q++) s -= val[q] * x[col[q]];
            x[i] += s * invDiag[i];
        }
    }
}
