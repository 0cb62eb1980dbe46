package org.facefit.param;

/** How {@link Parameterizer} solves its system. */
public enum SolverKind {
    /** Fill-reducing ordering, sparse LU, two back-substitutions ({@link org.facefit.linalg.SparseSolver}). */
    DIRECT,
    /**
     * BiCGSTAB preconditioned by smoothed-aggregation multigrid ({@link org.facefit.linalg.MultigridSolver}), u and v each to
     * the relative residual given to {@link Parameterizer#solver}; no ordering, no factor. Falls back to {@link #DIRECT} if it
     * does not converge.
     */
    MULTIGRID
}
