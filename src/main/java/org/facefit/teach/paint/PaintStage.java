package org.facefit.teach.paint;

import java.util.Locale;

/**
 * The stages of one painting (crafting paper §4, Fig. 3; image analogies, Hertzmann et al. 2001), in order. The
 * first five are shown per face component, the last once; each has a title, a short explanation and its equation
 * as HTML, like the other steppers' stages.
 */
public enum PaintStage {
    A("A: the photo's portrait", "A - PORTRAIT OF THE PHOTO",
            "The analogy's unfiltered example: a structural picture of the photo — here its luminance, smoothed — cut to a square "
                    + "around the face landmarks. The component's source region (the ellipse) is the only part of the photo this "
                    + "component may copy from.",
            "A = G<sub>&sigma;</sub> * Y(A&prime;), &nbsp; Y = 0.299 R + 0.587 G + 0.114 B"),
    A_PRIME("A′: the photo", "A PRIME - THE PHOTO",
            "The filtered example is the photo itself: the colour palette. Each painted pixel of the face is a pixel of A&prime; "
                    + "taken from inside the component's source region.",
            "A : A&prime; &nbsp;::&nbsp; B : B&prime;"),
    B("B: the face's portrait", "B - PORTRAIT OF THE FACE",
            "The target's structure: the face seen from the front, shaded by one light, in the same kind of picture as A. Its "
                    + "component region (the ellipse, widened by a margin for blending) is what this component paints.",
            "B(q) = k<sub>a</sub> + (1 &minus; k<sub>a</sub>) max(0, n(q)&middot;l)"),
    SEARCH("The search: where each pixel comes from", "SEARCH - SOURCE MAP",
            "Coarse to fine, in scan order, each B&prime; pixel q takes the A&prime; pixel p whose neighbourhood features (A and "
                    + "A&prime; around p against B and B&prime; around q, and one level coarser) match best: the approximate "
                    + "nearest neighbour p<sub>app</sub> or the coherent p<sub>coh</sub> that continues a neighbour's patch (§3.2). "
                    + "Left: the source map at the finest level, each pixel coloured by the position of the A&prime; pixel it copies; "
                    + "right: A&prime; in the same colours.",
            "p = p<sub>coh</sub> if d<sub>coh</sub> &le; d<sub>app</sub> (1 + 2<sup>l&minus;L</sup> &kappa;), else p<sub>app</sub>"),
    B_PRIME("B′: the painted component", "B PRIME - PAINTED",
            "The component painted: B&prime;(q) = A&prime;(p) for the chosen p, every pixel of the target region. Patches of the "
                    + "photo's own texture (skin pores, lashes, lip lines) carry over where the structures match.",
            "B&prime;(q) = A&prime;(p(q))"),
    TEXTURE("Blended and on the face", "BLENDED AND ON THE FACE",
            "The components' paintings are joined by multi-band blending (Burt and Adelson: Laplacian pyramids weighted by the "
                    + "masks' Gaussian pyramids), then every texel of the face's texture takes the painting where the front view "
                    + "sees its surface point; the rest of the head takes the skin's mean colour.",
            "B&prime; = &Sigma;<sub>l</sub> expand(&Sigma;<sub>k</sub> G<sub>l</sub>(M<sub>k</sub>) L<sub>l</sub>(B&prime;<sub>k</sub>)"
                    + " / &Sigma;<sub>k</sub> G<sub>l</sub>(M<sub>k</sub>))");

    private final String title, label, explanation, equation;

    PaintStage(String title, String label, String explanation, String equation) {
        this.title = title;
        this.label = label;
        this.explanation = explanation;
        this.equation = equation;
    }

    public String title() { return title; }

    /** The title in the pictures' pixel font (capitals, digits and a little punctuation). */
    public String label() { return label; }

    /** Short explanation (HTML fragment). */
    public String explanation() { return explanation; }

    /** The stage's equation (HTML fragment). */
    public String equation() { return equation; }

    /** 1-based number shown to the user. */
    public int number() { return ordinal() + 1; }

    /** Whether the stage is shown once per component (all but the last). */
    public boolean perComponent() { return this != TEXTURE; }

    /** File-name stem, e.g. {@code teach-paint-4-search-left-eye} ({@code component} ignored by the last stage). */
    public String fileStem(String component) {
        String s = "teach-paint-" + number() + "-" + name().toLowerCase(Locale.ROOT).replace('_', '-');
        return perComponent() ? s + "-" + component : s;
    }

    /** Whole HTML page for the explanation pane. */
    public String html(String component) {
        return "<html><body style='font-family:sans-serif'><h2>" + number() + ". " + title
                + (perComponent() ? " — " + component : "") + "</h2><p>" + explanation
                + "</p><p style='font-family:serif; font-size:115%'><i>" + equation + "</i></p></body></html>";
    }
}
