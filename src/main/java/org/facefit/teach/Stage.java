package org.facefit.teach;

import java.util.Locale;
/**
 * The stages of the teaching stepper, in order, each with a title, a short explanation and its
 * equation as HTML (no LaTeX engine: sub/superscripts and Greek letters).
 */
public enum Stage implements LessonStage {
    FEATURES("Feature points",
            "The user picks feature points on the 3D model and the matching points on the texture (paper §3.2, Fig. 3). "
                    + "Each pair is a correspondence; the mapping must send the mesh point onto its texture point.",
            "(p<sub>k</sub> &isin; mesh, t<sub>k</sub> &isin; texture), k = 1 &hellip; K"),
    CONTOURS("Contour interpolation",
            "Consecutive feature points of a contour are joined on the mesh by shortest edge paths. "
                    + "The texture points of the path vertices between two features are interpolated by 3D arc length (§4.3).",
            "t(s) = t<sub>a</sub> + (s &minus; s<sub>a</sub>) / (s<sub>b</sub> &minus; s<sub>a</sub>) "
                    + "&middot; (t<sub>b</sub> &minus; t<sub>a</sub>)"),
    FLATTENED("Flattened region",
            "The face inside the border contour is flattened (§4.3; the paper uses Floater's shape-preserving weights, "
                    + "FaceFit by default his mean value weights, Floater 2003 — the project's mapping.parameterization): "
                    + "the border goes onto a convex curve (a circle) by chord length; every interior vertex is the "
                    + "weighted combination of its neighbours, a sparse linear system.",
            "u<sub>i</sub> = &Sigma;<sub>j&isin;N(i)</sub> &lambda;<sub>ij</sub> u<sub>j</sub> (interior i), "
                    + "&nbsp; u<sub>b</sub> on the circle (border b)"),
    WEIGHTS("Mean-value weights",
            "Weights of the chosen vertex (click a vertex in the flattened view): the angles &alpha;<sub>j</sub> at v<sub>i</sub> "
                    + "between consecutive neighbours, measured on the 3D mesh, give Floater's mean value weights (Floater 2003, Eq. 5.1). "
                    + "They are positive, sum to 1, and the flattened vertex is their combination of its flattened neighbours.",
            "w<sub>ij</sub> = (tan(&alpha;<sub>j&minus;1</sub>/2) + tan(&alpha;<sub>j</sub>/2)) "
                    + "/ &#8214;v<sub>j</sub> &minus; v<sub>i</sub>&#8214;, "
                    + "&nbsp; &lambda;<sub>ij</sub> = w<sub>ij</sub> / &Sigma;<sub>k</sub> w<sub>ik</sub>"),
    TRANSFER("Barycentric transfer",
            "The chosen vertex's mean value coordinates &mu;<sub>p</sub> with respect to the flattened polygon "
                    + "(border and inner contours; Hormann&ndash;Floater 2006 for several loops) are applied to the texture polygon: "
                    + "that is its texture coordinate (§4.3).",
            "uv(x) = &Sigma;<sub>p</sub> &mu;<sub>p</sub>(x) &middot; t<sub>p</sub>, "
                    + "&nbsp; &mu;<sub>p</sub> = w<sub>p</sub> / &Sigma; w<sub>q</sub>, "
                    + "&nbsp; w<sub>p</sub> = (tan(&alpha;<sub>p&minus;1</sub>/2) + tan(&alpha;<sub>p</sub>/2)) "
                    + "/ &#8214;x &minus; x<sub>p</sub>&#8214;"),
    UVS("UVs over the texture",
            "Every vertex of the region gets its texture coordinate; the UV mesh drawn on the photo shows where each triangle "
                    + "takes its colour. The rest of the head is extended outside the face polygon. The barycentric map folds "
                    + "some triangles at the sharp mouth and eye corners (no convex-combination map onto a domain with "
                    + "non-convex holes is one-to-one), so FaceFit then moves the free vertices near the folds to a fold-free "
                    + "map of least distortion, feature points fixed (Garanzha et al. 2021, foldover-free maps).",
            "(u, v) = (x / W, 1 &minus; y / H)"),
    TEXTURED("Textured model",
            "The model drawn with the new UVs: the feature points land on their texture points, "
                    + "the rest follows smoothly (§4.3, Fig. 8c).",
            "colour(p) = texture(uv(p))"),
    TEMPLATE("Template fit",
            "The mouth and eye contours are represented by parabolic 3D curve templates (§4.4, Eq. 2); the template's "
                    + "parameters are fitted to the mesh contour by least squares.",
            "x = t, &nbsp; y = w<sub>i</sub> (1 &minus; (t / L<sub>M</sub>)<sup>2</sup>), "
                    + "&nbsp; z = h<sub>i</sub> (1 &minus; (t / L<sub>M</sub>)<sup>2</sup>)"),
    REMAP("Drag and remap",
            "Changing a template parameter (dragging a curve) deforms the mesh around the feature; the texture is mapped again "
                    + "and the user judges the result (texture mapping feedback, §4.5, Fig. 9b vs 9c).",
            "w<sub>i</sub> &rarr; w<sub>i</sub> + &Delta;w &nbsp;&rArr;&nbsp; mesh deformed &rArr; flatten &rArr; uv");

    private final String title, explanation, equation;

    Stage(String title, String explanation, String equation) {
        this.title = title;
        this.explanation = explanation;
        this.equation = equation;
    }

    @Override public String title() { return title; }
    @Override public String explanation() { return explanation; }
    @Override public String equation() { return equation; }
    /** File-name stem, e.g. {@code teach-4-weights}. */
    @Override public String fileStem() { return "teach-" + number() + "-" + name().toLowerCase(Locale.ROOT); }

    /**
     * The explanation on computed data: the same as {@link #explanation()} except for the drag-and-remap
     * stage, which says whether it shows the user's own drag (the project's template parameters against
     * the fitted ones) or, when nothing was dragged, the demo change.
     */
    public String explanation(TeachData d) {
        if (this != REMAP || d == null || d.remap() == null) return explanation;
        TeachData.Remap m = d.remap();
        if (m.demo()) {
            return "<b>Demo</b>: nothing has been dragged in this project, so this stage changes one parameter by a fixed amount ("
                    + m.template() + " " + m.parameter() + "). " + explanation
                    + " Drag a template curve in the editor, then open the stepper again to see your own drag here.";
        }
        boolean closed = m.changes().stream().anyMatch(c -> c.parameter().equals("open"));
        long n = m.changes().stream().filter(c -> !c.parameter().equals("open")).count();
        return "<b>Your drag</b>: the project's template parameters (after) against the fitted ones (before)"
                + (closed ? "; the mouth is closed (middle curves 1 and 2 merged, §4.4)" : "")
                + (n > 0 ? "; " + n + " parameter" + (n == 1 ? "" : "s") + " changed, the largest " + m.template() + " "
                        + m.parameter() : "")
                + ". The changed parameters deform the mesh around the feature; the texture is mapped again and you judge the "
                + "result (texture mapping feedback, §4.5, Fig. 9b vs 9c).";
    }

    /** The equation on computed data (see {@link #explanation(TeachData)}). */
    public String equation(TeachData d) {
        if (this != REMAP || d == null || d.remap() == null) return equation;
        TeachData.Remap m = d.remap();
        if (m.demo()) {
            return "demo: w<sub>i</sub> &rarr; w<sub>i</sub> + &Delta;w &nbsp;&rArr;&nbsp; mesh deformed &rArr; flatten &rArr; uv";
        }
        boolean closed = m.changes().stream().anyMatch(c -> c.parameter().equals("open"));
        return "&theta;<sub>fit</sub> &rarr; &theta;<sub>project</sub> &nbsp;&rArr;&nbsp; mesh deformed &rArr; flatten &rArr; uv"
                + (closed ? " &nbsp; (closed: w<sub>middle</sub> = (w<sub>middle1</sub> + w<sub>middle2</sub>) / 2, likewise h)" : "");
    }

    /** Whole HTML page on computed data. */
    public String html(TeachData d) {
        return page(explanation(d), equation(d));
    }
}
