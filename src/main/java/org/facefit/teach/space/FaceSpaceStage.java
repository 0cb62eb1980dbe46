package org.facefit.teach.space;

import java.util.Locale;
import org.facefit.teach.LessonStage;

/**
 * The stages of the face-space lesson (the second paper's §2, offline data processing), in order,
 * each with a title, a short explanation and its equation as HTML, like the mapping stepper's
 * {@link org.facefit.teach.Stage}. Their numbers are in {@link FaceSpaceTables}.
 */
public enum FaceSpaceStage implements LessonStage {
    CURVES("Eight contour curves",
            "The reference face carries the paper's eight contour curves as vertex chains along mesh edges: both eyes, both "
                    + "eyebrows, the nose, the upper and the lower lip and the face border (§2). Pulling a curve is how a face "
                    + "is crafted later.",
            "C<sub>c</sub> = (v<sub>c,1</sub>, &hellip;, v<sub>c,n<sub>c</sub></sub>), &nbsp; c = 1 &hellip; 8"),
    POPULATION("The population",
            "FaceFit ships no scanned faces, so the dataset is sampled from the CC0 MakeHuman morph targets: each face adds "
                    + "weighted target displacements to the head (macro, region and face-unit targets; seeded), then is "
                    + "aligned rigidly to the reference on the face regions (Umeyama, no scale).",
            "S<sub>i</sub> = R<sub>i</sub> (S&#772; + &Sigma;<sub>t</sub> w<sub>it</sub> &Delta;<sub>t</sub>) + T<sub>i</sub>"),
    MODES("Mean and modes",
            "Principal component analysis of the aligned faces (Blanz and Vetter's morphable model): the mean face and "
                    + "orthonormal modes by decreasing variance, kept until they explain the keep fraction. A face is the mean "
                    + "plus a weighted sum of modes; moving one coefficient within &plusmn;3&sigma; shows what that mode changes.",
            "S = S&#772; + &Sigma;<sub>i</sub> c<sub>i</sub> u<sub>i</sub>, "
                    + "&nbsp; c<sub>i</sub> = u<sub>i</sub>&middot;(S &minus; S&#772;), &nbsp; var(c<sub>i</sub>) = &lambda;<sub>i</sub>"),
    REGIONS("Regions",
            "The bottom level of the paper's Fig. 2: a PCA space per face region (eyes, eyebrows, nose, mouth, cheeks, "
                    + "forehead, chin, face border) over the region's vertices only; projecting into a region's space changes "
                    + "only that region.",
            "S<sub>r</sub> = S&#772;<sub>r</sub> + &Sigma;<sub>i</sub> c<sub>r,i</sub> u<sub>r,i</sub>"),
    LANDMARKS("Anthropometric landmarks",
            "Farkas's facial landmarks (en, ex, n, sn, ch, gn, &hellip;) are vertices of the reference face, so every face "
                    + "of the space has them: measurements are distances between landmarks, straight in 3D or along an axis.",
            "d(a, b) = &#8214;x<sub>a</sub> &minus; x<sub>b</sub>&#8214;"),
    PROPORTION("A proportion",
            "A proportion is the ratio of two measurements, compared with its norm by a z-score; the tables give no SD for "
                    + "ratios, so it is estimated from the two measurements' SDs as if they were independent.",
            "r = d<sub>1</sub> / d<sub>2</sub>, &nbsp; z = (r &minus; r&#772;) / sd<sub>r</sub>, "
                    + "&nbsp; sd<sub>r</sub> &asymp; r&#772; &radic;((sd<sub>1</sub>/d&#772;<sub>1</sub>)<sup>2</sup> "
                    + "+ (sd<sub>2</sub>/d&#772;<sub>2</sub>)<sup>2</sup>)");

    private final String title, explanation, equation;

    FaceSpaceStage(String title, String explanation, String equation) {
        this.title = title;
        this.explanation = explanation;
        this.equation = equation;
    }

    @Override public String title() { return title; }

    @Override public String explanation() { return explanation; }

    @Override public String equation() { return equation; }

    /** File-name stem, e.g. {@code teach-space-3-modes}. */
    @Override public String fileStem() { return "teach-space-" + number() + "-" + name().toLowerCase(Locale.ROOT); }
}
