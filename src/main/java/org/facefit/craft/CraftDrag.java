package org.facefit.craft;

/** A drag in progress, on the face's own mesh ({@link PullDrag}) or through a coarser one ({@link RefinedDrag}). */
public interface CraftDrag {
    /** One drag step with the total pull {@code d} (x y z, mesh units) since the begin; the face for it (a new array). */
    double[] step(double[] d);

    /** The face at the start of the drag (a copy). */
    double[] before();

    /** The grabbed handle (on the level the pull is solved on). */
    PullHandle handle();

    PullMode mode();

    /** The last step's total pull (a copy). */
    double[] pull();
}
