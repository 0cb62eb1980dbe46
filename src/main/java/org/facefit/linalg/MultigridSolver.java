package org.facefit.linalg;

import org.ejml.data.DMatrixSparseCSC;

/**
 * Iterative solver for {@code A x = b} with a square sparse M-matrix (the convex-combination maps
 * of the parameterisation): BiCGSTAB ({@link BiCgStab}) preconditioned by one V-cycle of smoothed-
 * aggregation multigrid ({@link SmoothedAggregation}). No fill-reducing ordering and no factor: the
 * set-up is the multigrid hierarchy, linear in the size of A, and each solve a few dozen V-cycles.
 *
 * <p>Calling order: 1. {@link #precompute} (builds the hierarchy), 2. {@link #solve} as often as
 * needed (several right-hand sides, on up to two threads, each to the relative residual
 * {@link #tolerance(double)}), 3. optionally {@link #update} for new values of A on the same
 * pattern: later solves iterate on the new A with the old hierarchy as the preconditioner, until
 * {@link #precompute} is called again. Not thread-safe.
 */
public final class MultigridSolver {
    /** Default relative residual ‖b − A x‖/‖b‖ of {@link #solve}. */
    public static final double DEFAULT_TOLERANCE = 5e-11;

    private double tolerance = DEFAULT_TOLERANCE;
    private int maxIterations = 200;
    private SmoothedAggregation amg;
    private CsrMatrix a;
    private SmoothedAggregation.Cycle[] cycles = new SmoothedAggregation.Cycle[0];
    private BiCgStab[] workspaces = new BiCgStab[0];
    private int lastIterations;
    private double lastResidual;

    /** Relative residual each solve stops at (default {@link #DEFAULT_TOLERANCE}). */
    public MultigridSolver tolerance(double tol) {
        if (!(tol > 0)) throw new IllegalArgumentException("tolerance must be positive: " + tol);
        tolerance = tol;
        return this;
    }

    /** Iterations (each two V-cycles) after which a solve gives up (default 200). */
    public MultigridSolver maxIterations(int n) {
        if (n < 1) throw new IllegalArgumentException("maxIterations must be positive: " + n);
        maxIterations = n;
        return this;
    }

    /**
     * Builds the multigrid hierarchy of the n by n matrix A.
     *
     * @throws IllegalArgumentException if A is not square
     * @throws IllegalStateException if A has a zero diagonal entry or its coarsest level is singular
     */
    public void precompute(DMatrixSparseCSC matrix) {
        if (matrix.numRows != matrix.numCols) throw new IllegalArgumentException("not square: " + matrix.numRows + "x" + matrix.numCols);
        a = CsrMatrix.of(matrix);
        amg = SmoothedAggregation.of(a);
        cycles = new SmoothedAggregation.Cycle[0];
        workspaces = new BiCgStab[0];
    }

    /** New values of A on the pattern given to {@link #precompute}; the hierarchy is kept as the preconditioner. */
    public void update(DMatrixSparseCSC matrix) {
        if (a == null) throw new IllegalStateException("precompute first");
        CsrMatrix next = CsrMatrix.of(matrix);
        if (next.rows != a.rows || next.nonZeros() != a.nonZeros()) throw new IllegalArgumentException("pattern differs from precompute");
        a = next;
    }

    /**
     * Solves {@code A x[k] = b[k]} for every k, from the x given (zeros, or a previous solution
     * as a warm start), the right-hand sides split between two threads on a multi-core machine.
     *
     * @return whether every right-hand side reached the tolerance
     */
    public boolean solve(double[][] b, double[][] x) {
        if (a == null) throw new IllegalStateException("precompute first");
        if (b.length != x.length) throw new IllegalArgumentException(b.length + " right-hand sides but " + x.length + " solutions");
        int m = b.length, n = a.rows;
        for (int k = 0; k < m; k++) {
            if (b[k].length != n || x[k].length != n) throw new IllegalArgumentException("expected vectors of length " + n + ", got "
                    + b[k].length + " and " + x[k].length);
        }
        if (cycles.length < m) {
            cycles = new SmoothedAggregation.Cycle[m];
            workspaces = new BiCgStab[m];
            for (int k = 0; k < m; k++) {
                cycles[k] = amg.cycle();
                workspaces[k] = new BiCgStab(n);
            }
        }
        int[] its = new int[m];
        double[] res = new double[m];
        int threads = Jobs.parallel() ? Math.min(2, m) : 1;
        Jobs.run(threads, t -> {
            for (int k = t; k < m; k += threads) {
                its[k] = workspaces[k].solve(a, cycles[k], b[k], x[k], tolerance, maxIterations);
                res[k] = workspaces[k].lastResidual();
            }
        });
        lastIterations = 0;
        lastResidual = 0;
        for (int k = 0; k < m; k++) {
            lastIterations = Math.max(lastIterations, its[k]);
            lastResidual = Math.max(lastResidual, res[k]);
        }
        return lastResidual <= tolerance;
    }

    /** The most iterations any right-hand side of the last {@link #solve} took. */
    public int lastIterations() { return lastIterations; }

    /** The largest relative residual of the last {@link #solve}. */
    public double lastResidual() { return lastResidual; }

    /** The tolerance in use. */
    public double tolerance() { return tolerance; }

    /** Levels of the hierarchy, the finest included. */
    public int levels() { return amg.levels(); }

    /** Unknowns of level l (0 the finest). */
    public int levelSize(int l) { return amg.size(l); }

    /** Stored entries of all levels over those of A. */
    public double operatorComplexity() { return amg.operatorComplexity(); }

    /** Size n of the system. */
    public int size() { return a.rows; }
}
