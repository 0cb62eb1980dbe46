package org.facefit.ui.craft;

import org.facefit.anthropometry.AnthropometryTable;
import org.facefit.anthropometry.ConstraintSet;
import org.facefit.anthropometry.FaceMeasurer;
import org.facefit.anthropometry.SourceSet;
import org.facefit.craft.CraftOptions;
import org.facefit.craft.CraftSession;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.FaceSpaces;
import org.facefit.facespace.ReferenceModel;

/**
 * What Craft mode needs, read once in the background: the face space's reference model (the standard
 * face with its eight contour curves and landmarks), the two-level face space (the modes of §3.2),
 * the anthropometric norms (Weinberg 2016, female, as the {@code craft} command uses) and a
 * {@link CraftSession} on them.
 */
record CraftResources(ReferenceModel reference, CraftSession session, FaceMeasurer measurer) {
    /** The head is in decimetres: millimetres per mesh unit. */
    static final double MM_PER_UNIT = 100;

    /** Reads or builds everything (seconds on a cold cache): call off the event thread. */
    static CraftResources load() {
        ReferenceModel ref = ReferenceModel.embedded();
        FaceSpace space = FaceSpaces.defaultSpace();
        ConstraintSet norms = AnthropometryTable.embedded().constraintSet(SourceSet.WEINBERG_2016, "F");
        CraftSession s = new CraftSession(ref, space, norms, CraftOptions.defaults());
        return new CraftResources(ref, s, new FaceMeasurer(norms, MM_PER_UNIT));
    }
}
