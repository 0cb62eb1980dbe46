package org.facefit.teach.craft;

import java.util.Locale;
import org.facefit.teach.LessonStage;

/**
 * The stages of one pull (the second paper's §3, crafting a face), in order, each with a title, a
 * one-sentence explanation citing the paper and its equation as HTML, like the face-space lesson's
 * {@link org.facefit.teach.space.FaceSpaceStage}. Their numbers are in {@link PullTables}; the data is a
 * {@link org.facefit.craft.PullStages}.
 */
public enum PullStage implements LessonStage {
    SOI("Segment of interest (peeling)",
            "Pulling a point of a contour curve moves a segment of that curve, peeled outwards from the grabbed point as the "
                    + "pull grows (FiberMesh, as paper 001 §3.1 cites); each segment vertex gets the pull times its peeling weight "
                    + "w<sub>i</sub>, and the region of interest around it (blue) is solved while its border ring (grey) stays.",
            "v&prime;<sub>i</sub> = v<sub>i</sub> + w<sub>i</sub> d, &nbsp; i &isin; C<sub>1</sub>"),
    SOLVE("Laplacian solve",
            "Eq. 2 of paper 001 §3.1 before any PCA: the ROI's vertices keep their differential coordinates &beta; (the "
                    + "Laplacians before the pull, rotated and rescaled with the surface so the pull does not shear it) while the "
                    + "SOI vertices reach their targets v&prime; (crosses) and the FAE terms of the next stage pull the landmarks; "
                    + "the colour is the change, unrectified.",
            "argmin<sub>v</sub> &Sigma;<sub>i</sub> &#8214;L(v<sub>i</sub>) &minus; &beta;<sub>i</sub>&#8214;<sup>2</sup> "
                    + "+ &Sigma;<sub>i&isin;C<sub>1</sub></sub> &#8214;v<sub>i</sub> &minus; v&prime;<sub>i</sub>&#8214;<sup>2</sup>"),
    FAE("Anthropometric targets (FAE)",
            "Eq. 1 of paper 001 §3.1: each anthropometric landmark in the ROI (red) is drawn towards the target its table "
                    + "proportions give, from its co-landmark (green) by the norm's proportion of the other measurement (the "
                    + "paper's EX example; crosses), weighted by the norms' SDs; Eq. 2 adds these terms to the solve.",
            "FAE = &Sigma;<sub>k</sub> &omega;<sub>k</sub> &#8214;v<sub>k</sub> &minus; (v<sub>co(k)</sub> "
                    + "+ prop<sub>k</sub> &middot; propFraction<sub>k</sub>)&#8214;<sup>2</sup>"),
    WORKING_REGION("Working-region mode",
            "Paper 001 §3.2, working-region mode: the solved face's pulled region is projected into that region's PCA space "
                    + "and faded in over the region's support, so the region stays a plausible region; the rest of the face keeps "
                    + "its shape before the pull.",
            "F<sub>r</sub> = S&#772;<sub>r</sub> + U<sub>r</sub> U<sub>r</sub><sup>T</sup> (x<sub>r</sub> &minus; S&#772;<sub>r</sub>)"),
    REGIONAL("Regional mode",
            "Paper 001 §3.2, regional mode: the working-region result is fitted in the global PCA space as well and the region "
                    + "becomes the half-half blend of the two, so it agrees with the whole face; nothing outside the region's "
                    + "support changes.",
            "x<sub>r</sub> = &frac12; F<sub>r</sub> + &frac12; G<sub>r</sub>"),
    GLOBAL("Global mode",
            "Paper 001 §3.2, global mode: the change of the region is propagated up the two-level hierarchy (after Zhang et "
                    + "al. 2003) to the global PCA space, so every region follows and the face lies in the global span.",
            "x = G = S&#772; + U U<sup>T</sup> (x&#771; &minus; S&#772;)"),
    COMPARE("The modes side by side",
            "The same pull from the same face in every mode of paper 001 §3.2: the Laplacian solve alone, working-region, "
                    + "regional and global, coloured by each vertex's change on one scale, with the largest change in mm.",
            "&Delta;<sub>i</sub> = &#8214;x<sub>i</sub> &minus; x<sub>i</sub><sup>before</sup>&#8214;");

    private final String title, explanation, equation;

    PullStage(String title, String explanation, String equation) {
        this.title = title;
        this.explanation = explanation;
        this.equation = equation;
    }

    @Override public String title() { return title; }

    @Override public String explanation() { return explanation; }

    @Override public String equation() { return equation; }

    /** File-name stem, e.g. {@code teach-pull-2-solve}. */
    @Override public String fileStem() { return "teach-pull-" + number() + "-" + name().toLowerCase(Locale.ROOT).replace('_', '-'); }
}
