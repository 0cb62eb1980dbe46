package org.facefit.linalg;

import java.util.Arrays;
import org.ejml.data.DMatrixSparseCSC;

/**
 * Multifrontal sparse LU without pivoting, {@code A = L U}, for square matrices whose factorization
 * needs no pivoting (the row diagonally dominant M-matrices of convex-combination maps), on the
 * symmetric pattern: L has the pattern of the Cholesky factor of {@code pattern(A + Aᵀ)}, U its
 * transpose's. The columns are grouped into supernodes ({@link SupernodalStructure}); each is
 * factored as a dense frontal matrix — the original entries plus the children's update matrices
 * (extend-add), a partial LU of its pivot columns, and the Schur complement as one dense
 * matrix product handed to its parent (Duff and Reid 1983; Liu, "The multifrontal method for sparse
 * matrix solution", SIAM Review 34, 1992). Independent subtrees of the supernodal elimination tree
 * are factored on separate threads.
 *
 * <p>Apply a fill-reducing ordering first (the matrix is factored as given; {@link NestedDissection}
 * gives the large fronts that make the dense kernels pay). Calling order: {@link #precompute},
 * then {@link #solve} any number of times, {@link #refactor} for new values on the same pattern.
 * Not thread-safe.
 */
public final class SupernodalLu {
    /** A pivot smaller than this times the largest |a_kk| means the matrix needs pivoting: refused. */
    public static final double PIVOT_TOLERANCE = 1e-12;
    /** Below this many multiply-adds the factorization runs on one thread. */
    private static final double PARALLEL_WORK = 2e6;

    private int n;
    private SupernodalStructure st;
    private SquarePattern pattern;
    private int[] ap, ai, tp, ti, tPos;
    // the factor in one array (no per-supernode objects for the collector to copy): supernode s has
    // its first k front rows (U11, U12, and L11 strictly below the diagonal) at uOff[s], k by m
    // row-major, and L21 at uOff[s] + k·m, (m − k) by k row-major
    private double[] vals;
    private int[] uOff;
    private int[] childStart, children;
    private int[][] schedule;    // supernodes per thread (independent subtrees), then the rest
    private final int threads;

    /** On as many threads as the machine has cores, at most two. */
    public SupernodalLu() {
        this(Math.min(2, Runtime.getRuntime().availableProcessors()));
    }

    public SupernodalLu(int threads) {
        if (threads < 1) throw new IllegalArgumentException("threads must be positive: " + threads);
        this.threads = threads;
    }

    /** Symbolic analysis and numeric factorization of the n by n matrix A. */
    public void precompute(DMatrixSparseCSC a) {
        pattern = new SquarePattern(a);
        n = pattern.n;
        ap = pattern.ap;
        ai = pattern.ai;
        tp = pattern.tp;
        ti = pattern.ti;
        tPos = pattern.tPos;
        st = SupernodalStructure.of(n, pattern.sp, pattern.si);
        uOff = new int[st.count + 1];
        long total = 0;
        for (int t = 0; t < st.count; t++) {
            uOff[t] = (int) total;
            total += (long) st.columns(t) * (2L * st.size(t) - st.columns(t));
            if (total > Integer.MAX_VALUE - 16) throw new IllegalStateException("factor too large for one array: " + total + " entries");
        }
        uOff[st.count] = (int) total;
        vals = new double[(int) total];
        childStart = new int[st.count + 1];
        for (int c = 0; c < st.count; c++) if (st.parent[c] >= 0) childStart[st.parent[c] + 1]++;
        for (int c = 0; c < st.count; c++) childStart[c + 1] += childStart[c];
        children = new int[childStart[st.count]];
        int[] fill = Arrays.copyOf(childStart, st.count);
        for (int c = 0; c < st.count; c++) if (st.parent[c] >= 0) children[fill[st.parent[c]]++] = c;
        schedule = FrontSchedule.of(st, threads, PARALLEL_WORK);
        refactor(a);
    }

    /**
     * Numeric factorization of new values of A on the pattern given to {@link #precompute}.
     *
     * @throws IllegalStateException if a pivot is (near) zero: the matrix needs pivoting or is singular
     */
    public void refactor(DMatrixSparseCSC a) {
        if (!pattern.fits(a)) throw new IllegalArgumentException("pattern differs from precompute");
        double[] av = a.nz_values;
        double tiny = PIVOT_TOLERANCE * pattern.maxDiagonal(av);
        double[][] update = new double[st.count][];
        int parallel = schedule.length - 1;
        Jobs.run(parallel, t -> factorAll(schedule[t], av, tiny, update, false));
        factorAll(schedule[parallel], av, tiny, update, parallel > 0);
    }

    private void factorAll(int[] supernodes, double[] av, double tiny, double[][] update, boolean twoThreads) {
        int[] pos = new int[n];
        int maxM = 0;
        for (int t : supernodes) maxM = Math.max(maxM, st.size(t));
        double[] front = new double[maxM * maxM];
        for (int t : supernodes) factor(t, av, tiny, update, pos, front, twoThreads);
    }

    /** Assembles, partially factors and stores supernode s; leaves its update matrix in update[s]. */
    private void factor(int s, double[] av, double tiny, double[][] update, int[] pos, double[] front, boolean twoThreads) {
        int f = st.first[s], l = st.first[s + 1], k = l - f;
        int r0 = st.rowStart[s], m = st.size(s);
        int[] rows = st.rows;
        for (int t = 0; t < m; t++) pos[rows[r0 + t]] = t;
        Arrays.fill(front, 0, m * m, 0);
        for (int j = f; j < l; j++) {
            int cj = j - f;
            for (int q = ap[j]; q < ap[j + 1]; q++) {
                int i = ai[q];
                if (i >= f) front[pos[i] * m + cj] += av[q];
            }
            for (int q = tp[j]; q < tp[j + 1]; q++) {
                int i = ti[q];
                if (i >= l) front[cj * m + pos[i]] += av[tPos[q]];
            }
        }
        // extend-add of the children's update matrices
        for (int q = childStart[s]; q < childStart[s + 1]; q++) extendAdd(children[q], update, front, m, pos);
        DenseFront.factor(front, m, k, tiny, f, twoThreads);
        // U11 (with L11 strictly below its diagonal) and U12: the first k rows; L21: rows k.. of the first k columns
        int o = uOff[s], mu = m - k;
        System.arraycopy(front, 0, vals, o, k * m);
        o += k * m;
        for (int i = 0; i < mu; i++) System.arraycopy(front, (k + i) * m, vals, o + i * k, k);
        if (mu > 0 && st.parent[s] >= 0) {
            double[] u = new double[mu * mu];
            for (int i = 0; i < mu; i++) System.arraycopy(front, (k + i) * m + k, u, i * mu, mu);
            update[s] = u;
        }
    }

    /**
     * Adds child c's update matrix into the front at its rows' positions. The positions come in
     * runs of consecutive rows (both row lists are sorted), each run one contiguous copy-add.
     */
    private void extendAdd(int c, double[][] update, double[] front, int m, int[] pos) {
        double[] u = update[c];
        if (u == null) return;
        update[c] = null;
        int kc = st.columns(c), mc = st.size(c), mu = mc - kc;
        int base = st.rowStart[c] + kc;
        int[] rel = new int[mu], runStart = new int[mu + 1];
        int runs = 0;
        for (int t = 0; t < mu; t++) {
            rel[t] = pos[st.rows[base + t]];
            if (t == 0 || rel[t] != rel[t - 1] + 1) runStart[runs++] = t;
        }
        runStart[runs] = mu;
        for (int i = 0; i < mu; i++) {
            int row = rel[i] * m, ui = i * mu;
            for (int r = 0; r < runs; r++) {
                int j0 = runStart[r], len = runStart[r + 1] - j0;
                int dst = row + rel[j0], src = ui + j0;
                for (int j = 0; j < len; j++) front[dst + j] += u[src + j];
            }
        }
    }

    /** Solves {@code A x = b} for two right-hand sides at once (in place: b becomes x). */
    public void solve(double[] b0, double[] b1) {
        for (int s = 0; s < st.count; s++) forward(s, b0, b1);
        for (int s = st.count - 1; s >= 0; s--) backward(s, b0, b1);
    }

    /** Supernode s's part of the forward substitution with L: its own rows, then its L21 applied to the rows below. */
    private void forward(int s, double[] b0, double[] b1) {
        int[] rows = st.rows;
        int f = st.first[s], k = st.columns(s), m = st.size(s), r0 = st.rowStart[s];
        double[] u = vals;
        int ou = uOff[s], ol = ou + k * m;
        for (int i = 1; i < k; i++) {
            double s0 = b0[f + i], s1 = b1[f + i];
            int o = ou + i * m;
            for (int p = 0; p < i; p++) { s0 -= u[o + p] * b0[f + p]; s1 -= u[o + p] * b1[f + p]; }
            b0[f + i] = s0;
            b1[f + i] = s1;
        }
        for (int i = k; i < m; i++) {
            double s0 = 0, s1 = 0;
            int o = ol + (i - k) * k;
            for (int p = 0; p < k; p++) { s0 += u[o + p] * b0[f + p]; s1 += u[o + p] * b1[f + p]; }
            int r = rows[r0 + i];
            b0[r] -= s0;
            b1[r] -= s1;
        }
    }

    /** Supernode s's part of the backward substitution with U (the rows below it already solved). */
    private void backward(int s, double[] b0, double[] b1) {
        int[] rows = st.rows;
        int f = st.first[s], k = st.columns(s), m = st.size(s), r0 = st.rowStart[s];
        double[] up = vals;
        for (int p = k - 1; p >= 0; p--) {
            int o = uOff[s] + p * m;
            double s0 = b0[f + p], s1 = b1[f + p];
            for (int j = p + 1; j < k; j++) { s0 -= up[o + j] * b0[f + j]; s1 -= up[o + j] * b1[f + j]; }
            for (int j = k; j < m; j++) {
                int r = rows[r0 + j];
                s0 -= up[o + j] * b0[r];
                s1 -= up[o + j] * b1[r];
            }
            double d = up[o + p];
            b0[f + p] = s0 / d;
            b1[f + p] = s1 / d;
        }
    }

    /**
     * Solves {@code A X = B} for {@code m} right-hand sides at once, in place: {@code x} holds them
     * row-major ({@code x[i·m + j]} is row i of column j) and becomes the solutions. The factor is
     * read once for all columns (against once per pair for {@link #solve(double[], double[])}), and a
     * supernode whose rows of every column are zero when the forward substitution reaches it is
     * skipped: the forward pass of right-hand sides with few nonzeros (unit loads) touches only the
     * supernodes on their paths to the root of the elimination tree (Gilbert and Peierls 1988, the
     * reach of the nonzeros). Per column the same operations in the same order as the pair solve, so
     * the same solutions (the sign of an exact zero aside).
     */
    public void solveBlock(double[] x, int m) {
        if (m < 1 || x.length != (long) n * m) {
            throw new IllegalArgumentException("expected " + n + " by " + m + " values, got " + x.length);
        }
        double[] acc = new double[m];
        for (int s = 0; s < st.count; s++) if (!zeroRows(s, x, m)) forwardBlock(s, x, m, acc);
        for (int s = st.count - 1; s >= 0; s--) backwardBlock(s, x, m);
    }

    /** Whether supernode s's own rows are zero in every column of the block. */
    private boolean zeroRows(int s, double[] x, int m) {
        for (int i = st.first[s] * m, e = st.first[s + 1] * m; i < e; i++) if (x[i] != 0) return false;
        return true;
    }

    /** {@link #forward} on a row-major block of m columns. */
    private void forwardBlock(int s, double[] x, int mm, double[] acc) {
        int[] rows = st.rows;
        int f = st.first[s], k = st.columns(s), m = st.size(s), r0 = st.rowStart[s];
        double[] u = vals;
        int ou = uOff[s], ol = ou + k * m;
        for (int i = 1; i < k; i++) {
            int o = ou + i * m, xi = (f + i) * mm;
            for (int p = 0; p < i; p++) {
                double c = u[o + p];
                int xp = (f + p) * mm;
                for (int j = 0; j < mm; j++) x[xi + j] -= c * x[xp + j];
            }
        }
        for (int i = k; i < m; i++) {
            Arrays.fill(acc, 0);
            int o = ol + (i - k) * k;
            for (int p = 0; p < k; p++) {
                double c = u[o + p];
                int xp = (f + p) * mm;
                for (int j = 0; j < mm; j++) acc[j] += c * x[xp + j];
            }
            int xr = rows[r0 + i] * mm;
            for (int j = 0; j < mm; j++) x[xr + j] -= acc[j];
        }
    }

    /** {@link #backward} on a row-major block of m columns. */
    private void backwardBlock(int s, double[] x, int mm) {
        int[] rows = st.rows;
        int f = st.first[s], k = st.columns(s), m = st.size(s), r0 = st.rowStart[s];
        double[] up = vals;
        for (int p = k - 1; p >= 0; p--) {
            int o = uOff[s] + p * m, xp = (f + p) * mm;
            for (int j = p + 1; j < k; j++) {
                double c = up[o + j];
                int xj = (f + j) * mm;
                for (int q = 0; q < mm; q++) x[xp + q] -= c * x[xj + q];
            }
            for (int j = k; j < m; j++) {
                double c = up[o + j];
                int xj = rows[r0 + j] * mm;
                for (int q = 0; q < mm; q++) x[xp + q] -= c * x[xj + q];
            }
            double d = up[o + p];
            for (int q = 0; q < mm; q++) x[xp + q] = x[xp + q] / d;
        }
    }

    /** Solves {@code A x = b} in place for one right-hand side. */
    public void solve(double[] b) {
        solve(b, new double[n]);
    }

    /** Size n. */
    public int size() { return n; }

    /** Stored entries of L plus U, the explicit zeros of the supernodes included (the diagonal once). */
    public long nonZeros() {
        long nz = 0;
        for (int s = 0; s < st.count; s++) {
            long k = st.columns(s), m = st.size(s);
            nz += 2 * (k * m - k * (k + 1) / 2) + k;
        }
        return nz;
    }

    /** Number of supernodes. */
    public int supernodes() { return st.count; }
}
