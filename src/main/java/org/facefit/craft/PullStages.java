package org.facefit.craft;

import java.util.EnumMap;
import java.util.List;
import org.facefit.anthropometry.ConstraintSet;

/**
 * The stages of one pull as data, for teaching (the paper's §3 step by step): the segment of
 * interest with each chain vertex's peeling weight, the surface region of interest, the C1 targets,
 * the FAE targets of Eq. 1 with their proportions, the Laplacian solve of Eq. 2 alone, and the
 * result rectified in each mode of §3.2. {@link #of} runs the same pull once per mode (four drags of
 * {@code steps} steps each) from the same face; a front end shows them side by side.
 *
 * @param before        the face before the pull
 * @param roi           the ROI's vertices; {@code roiFixed} its fixed border ring
 * @param constrained   the C1 vertices; {@code peel} their peeling weights w_i; {@code targets} their v' (x y z)
 * @param faeTerms      the FAE terms; {@code faeTargets} their targets (x y z)
 * @param byMode        the face after the pull in each mode ({@link PullMode#NONE}: the Laplacian solve alone)
 */
public record PullStages(PullHandle handle, double[] pull, double[] before, int[] roi, int[] roiFixed, int[] constrained, double[] peel,
                         double[] targets, List<AnthropometricTargets.Term> faeTerms, double[] faeTargets,
                         EnumMap<PullMode, double[]> byMode, org.facefit.facespace.FaceRegion region) {
    /**
     * Runs the pull in every mode the face supports.
     *
     * @param rectifier the face space's modes, or null (then only NONE)
     */
    public static PullStages of(CraftFace face, double[] positions, PullHandle handle, double[] pull, int steps, CraftOptions options,
            ConstraintSet norms, CraftRectifier rectifier) {
        EnumMap<PullMode, double[]> out = new EnumMap<>(PullMode.class);
        PullDrag first = null;
        for (PullMode m : PullMode.values()) {
            if (m != PullMode.NONE && rectifier == null) continue;
            PullDrag d = new PullDrag(face, positions, handle, m, options, norms, rectifier);
            double[] r = null;
            for (int s = 1; s <= steps; s++) r = d.step(new double[] {pull[0] * s / steps, pull[1] * s / steps, pull[2] * s / steps});
            out.put(m, r);
            if (first == null) first = d;
        }
        double len = Math.sqrt(pull[0] * pull[0] + pull[1] * pull[1] + pull[2] * pull[2]);
        int[] c = first.constrained();
        double[] peel = new double[c.length];
        SegmentOfInterest soi = first.segment();
        if (soi == null) java.util.Arrays.fill(peel, 1);
        else {
            int[] chain = soi.chain();
            for (int i = 0; i < c.length; i++) {
                for (int k = 0; k < chain.length; k++) if (chain[k] == c[i]) peel[i] = soi.weight(k, len);
            }
        }
        org.facefit.facespace.FaceRegion region = rectifier == null ? null : rectifier.regionOf(handle, positions);
        return new PullStages(handle, pull.clone(), positions.clone(), first.roi().vertices(), first.roi().fixed(), c, peel,
                first.constraintTargets(), first.fae().terms(), first.faeTargets(), out, region);
    }
}
