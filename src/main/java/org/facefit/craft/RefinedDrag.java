package org.facefit.craft;

import org.facefit.anthropometry.ConstraintSet;

/**
 * A drag on a fine face solved on its coarse level ({@link Refinement}): the segment of interest,
 * Eq. 2 and the mode's rectification run on the coarse face ({@link PullDrag}); each step's coarse
 * displacement is carried up to the fine face. The fine face before the drag is kept, so every step
 * is absolute like {@link PullDrag}'s.
 */
public final class RefinedDrag implements CraftDrag {
    private final Refinement refinement;
    private final double[] fineBefore, coarseBefore;
    private final PullDrag coarse;

    /**
     * @param handle a handle on the coarse face (curve points index the coarse chains;
     *               {@link Refinement#coarseVertex} maps a fine vertex)
     */
    public RefinedDrag(Refinement refinement, double[] finePositions, PullHandle handle, PullMode mode, CraftOptions options,
            ConstraintSet norms, CraftRectifier rectifier) {
        this.refinement = refinement;
        this.fineBefore = finePositions.clone();
        this.coarseBefore = refinement.restrict(finePositions);
        this.coarse = new PullDrag(refinement.coarse(), coarseBefore, handle, mode, options, norms, rectifier);
    }

    @Override
    public double[] step(double[] d) {
        double[] c = coarse.step(d);
        double[] out = fineBefore.clone();
        refinement.prolong(coarseBefore, c, out);
        return out;
    }

    @Override
    public double[] before() { return fineBefore.clone(); }

    @Override
    public PullHandle handle() { return coarse.handle(); }

    @Override
    public PullMode mode() { return coarse.mode(); }

    @Override
    public double[] pull() { return coarse.pull(); }

    /** The coarse drag (its stages). */
    public PullDrag coarseDrag() { return coarse; }
}
