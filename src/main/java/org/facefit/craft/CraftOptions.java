package org.facefit.craft;

/**
 * The parameters of a pull, in mesh units (the embedded head is in decimetres).
 *
 * @param curveRoiRadius     geodesic radius of the surface region of interest around a grabbed curve point
 * @param vertexRoiRadius    the same for pulling anywhere
 * @param segmentStart       half-length (arc length each way) of the segment of interest at zero pull
 * @param peelRate           how much the half-length grows per unit of pull distance (the peeling rule,
 *                           {@link SegmentOfInterest})
 * @param segmentShare       the longest half-length as a share of {@code curveRoiRadius}
 * @param constraintWeight   W, the weight² of one SOI constraint of Eq. 2 against the Laplacian rows (weight 1);
 *                           {@link #HARD} makes them hard in effect
 * @param faeShare           α in [0, 1): the share of a landmark's W given to its FAE terms (Eq. 1); 0 turns FAE off
 */
public record CraftOptions(double curveRoiRadius, double vertexRoiRadius, double segmentStart, double peelRate,
                           double segmentShare, double constraintWeight, double faeShare) {
    /** A constraint weight that makes the SOI constraints hard to about 1e-6 of the pull. */
    public static final double HARD = 1e6;
    /** The default soft SOI constraint weight. */
    public static final double SOFT = 100;

    public CraftOptions {
        if (!(curveRoiRadius > 0) || !(vertexRoiRadius > 0)) throw new IllegalArgumentException("ROI radii must be positive");
        if (!(segmentStart > 0) || !(peelRate >= 0)) throw new IllegalArgumentException("segment start > 0 and peel rate >= 0");
        if (!(segmentShare > 0 && segmentShare < 1)) throw new IllegalArgumentException("segment share must be in (0, 1)");
        if (!(constraintWeight > 0)) throw new IllegalArgumentException("constraint weight must be positive");
        if (!(faeShare >= 0 && faeShare < 1)) throw new IllegalArgumentException("FAE share must be in [0, 1)");
    }

    /** The defaults for the decimetre head: ROI 50 mm (curves) / 35 mm (anywhere), segment 10 mm + 2.5 × pull. */
    public static CraftOptions defaults() {
        return new CraftOptions(0.5, 0.35, 0.1, 2.5, 0.7, SOFT, 0.5);
    }

    /** A copy without FAE. */
    public CraftOptions withoutFae() {
        return new CraftOptions(curveRoiRadius, vertexRoiRadius, segmentStart, peelRate, segmentShare, constraintWeight, 0);
    }

    /** A copy with the given FAE share. */
    public CraftOptions withFae(double share) {
        return new CraftOptions(curveRoiRadius, vertexRoiRadius, segmentStart, peelRate, segmentShare, constraintWeight, share);
    }

    /** A copy with the given SOI constraint weight. */
    public CraftOptions withConstraintWeight(double w) {
        return new CraftOptions(curveRoiRadius, vertexRoiRadius, segmentStart, peelRate, segmentShare, w, faeShare);
    }

    /** A copy scaled for a mesh in other units (every length times {@code k}). */
    public CraftOptions scaled(double k) {
        return new CraftOptions(curveRoiRadius * k, vertexRoiRadius * k, segmentStart * k, peelRate, segmentShare,
                constraintWeight, faeShare);
    }
}
