package org.facefit.param;

import java.util.Arrays;
import java.util.function.Consumer;
import org.ejml.data.DMatrixSparseCSC;
import org.facefit.linalg.MultigridSolver;
import org.facefit.linalg.SparseSolver;
import org.facefit.linalg.TwoColumns;

/**
 * The solve strategy of {@link Parameterizer}'s system {@code A x = b} for its two columns u and v:
 * either a fill-reducing ordering and sparse LU ({@link SolverKind#DIRECT}) or smoothed-aggregation
 * multigrid ({@link SolverKind#MULTIGRID}) that falls back to the LU when it does not converge.
 * After A's values change ({@link #markStale}) the direct path re-solves by defect correction
 * preconditioned by the old factorization, warm-started from the last solution, and refactors
 * when that stalls.
 *
 * <p>Calling order: 1. {@link #precompute} for a new A, 2. {@link #solve} for any right-hand side,
 * 3. after changing A's values in place {@link #markStale} then {@link #solve}, 4. {@link #commit}
 * to refactor for the current values.
 */
final class FlatteningSolve {
    private final Parameterizer.OrderingKind orderingKind;
    private final SparseSolver solver = new SparseSolver();
    private MultigridSolver multigrid;
    private DMatrixSparseCSC a;
    private boolean dirty;
    private boolean haveSolution;
    private double[] bu, bv;
    private double[] xu, xv, ru, rv, du, dv;
    private Parameterizer.SolveStats lastStats = new Parameterizer.SolveStats(true, 0, 0);
    private double orderingMs, factorMs;

    /** A strategy whose direct path orders the unknowns with {@code orderingKind}. */
    FlatteningSolve(Parameterizer.OrderingKind orderingKind) {
        this.orderingKind = orderingKind;
    }

    /**
     * Orders and factors A (direct), or builds the multigrid hierarchy; forgets the last solution.
     *
     * @param a                  the #unknowns square system matrix, kept and read again by later calls
     * @param kind               the solver to use
     * @param multigridTolerance relative residual every multigrid solve iterates to
     * @param onOrdering         receives the fill-reducing permutation before the factorization, or
     *                           null after the multigrid setup (nothing ordered); null: none
     */
    void precompute(DMatrixSparseCSC a, SolverKind kind, double multigridTolerance, Consumer<int[]> onOrdering) {
        this.a = a;
        long t1 = System.nanoTime(), t2 = t1;
        multigrid = null;
        if (kind == SolverKind.MULTIGRID) {
            multigrid = new MultigridSolver().tolerance(multigridTolerance);
            multigrid.precompute(a);
            if (onOrdering != null) onOrdering.accept(null);
        } else {
            int[] perm = orderingKind.create().order(a);
            t2 = System.nanoTime();
            if (onOrdering != null) onOrdering.accept(perm);
            solver.precompute(a, perm, SparseSolver.Kind.GENERAL);
        }
        long t3 = System.nanoTime();
        orderingMs = (t2 - t1) / 1e6;
        factorMs = (t3 - t2) / 1e6;
        dirty = false;
        haveSolution = false;
        int nu = a.numCols;
        xu = new double[nu]; xv = new double[nu];
        ru = new double[nu]; rv = new double[nu]; du = new double[nu]; dv = new double[nu];
    }

    /**
     * Solves {@code A x = b} for both columns into {@link #solutionU}, {@link #solutionV}.
     *
     * @param tolerance     relative residual the defect correction after {@link #markStale} stops at
     * @param maxIterations defect-correction steps before it refactors
     */
    void solve(double[] bu, double[] bv, double tolerance, int maxIterations) {
        this.bu = bu;
        this.bv = bv;
        if (multigrid != null) {
            solveIteratively();
        } else if (!dirty || !haveSolution) {
            if (dirty) commit();
            solver.solve(new double[][] {bu, bv}, new double[][] {xu, xv});
            lastStats = new Parameterizer.SolveStats(true, 0, residual());
        } else {
            iterate(tolerance, maxIterations);
        }
        haveSolution = true;
    }

    /**
     * BiCGSTAB with the multigrid hierarchy of the last precompute or commit, warm-started from the last
     * solution; if it does not converge, the system is ordered, factored and solved directly from then on.
     */
    private void solveIteratively() {
        if (!haveSolution) { Arrays.fill(xu, 0); Arrays.fill(xv, 0); }
        if (dirty) multigrid.update(a);
        if (multigrid.solve(new double[][] {bu, bv}, new double[][] {xu, xv})) {
            lastStats = new Parameterizer.SolveStats(false, multigrid.lastIterations(), residual());
            return;
        }
        int its = multigrid.lastIterations();
        multigrid = null;
        solver.precompute(a, orderingKind.create().order(a), SparseSolver.Kind.GENERAL);
        dirty = false;
        solver.solve(new double[][] {bu, bv}, new double[][] {xu, xv});
        lastStats = new Parameterizer.SolveStats(true, its, residual());
    }

    /** Defect correction preconditioned by the last factorization, warm-started from the last solution. */
    private void iterate(double tolerance, int maxIterations) {
        int it = 0;
        double res = residual();
        while (res > tolerance && it < maxIterations) {
            solver.solve(new double[][] {ru, rv}, new double[][] {du, dv});
            for (int r = 0; r < xu.length; r++) { xu[r] += du[r]; xv[r] += dv[r]; }
            it++;
            double next = residual();
            if (next > 0.9 * res && next > tolerance) { res = next; it = maxIterations; break; }
            res = next;
        }
        if (res > tolerance) {
            // too far from the factored geometry: refactor now and solve directly
            commit();
            solver.solve(new double[][] {bu, bv}, new double[][] {xu, xv});
            lastStats = new Parameterizer.SolveStats(true, it, residual());
        } else {
            lastStats = new Parameterizer.SolveStats(false, it, res);
        }
    }

    /** Sets ru, rv = b − A x and returns the combined relative residual. */
    private double residual() {
        return TwoColumns.residual(a, bu, bv, xu, xv, ru, rv);
    }

    /** A's values changed since the last factorization or hierarchy. */
    void markStale() { dirty = true; }

    /** Refactors (or rebuilds the hierarchy) for A's current values; a no-op if nothing changed. */
    void commit() {
        if (dirty && multigrid != null) {
            multigrid.precompute(a);
            dirty = false;
        } else if (dirty) {
            solver.refactor(a);
            dirty = false;
        }
    }

    /** Whether A changed since the last factorization or hierarchy. */
    boolean isStale() { return dirty; }
    /** Whether {@link #solve} ran since the last {@link #precompute}. */
    boolean hasSolution() { return haveSolution; }
    /** The u column of the last solution (live, #unknowns). */
    double[] solutionU() { return xu; }
    /** The v column of the last solution (live, #unknowns). */
    double[] solutionV() { return xv; }
    /** How the last solve went. */
    Parameterizer.SolveStats lastStats() { return lastStats; }
    /** Milliseconds the last precompute spent ordering (0 with multigrid). */
    double orderingMs() { return orderingMs; }
    /** Milliseconds the last precompute spent factoring or building the hierarchy. */
    double factorMs() { return factorMs; }
    /** Nonzeros of the LU factors (0 with the multigrid solver). */
    long factorNonZeros() { return multigrid != null ? 0 : solver.factorNonZeros(); }
    /** The solver in use ({@link SolverKind#DIRECT} after a multigrid fallback). */
    SolverKind solverInUse() { return multigrid != null ? SolverKind.MULTIGRID : SolverKind.DIRECT; }
}
