package org.facefit.mapping;

import java.util.Map;
import org.facefit.template.FeatureTemplate;
import org.facefit.template.TemplateApplier;
import org.facefit.template.TemplateFitter;

/**
 * One fitted template of a {@link TemplateSet} (FaceFit paper §4.4): the live template (its
 * current parameters), the parameters found by the fit, the mesh contour vertices of each curve,
 * the precomputed deformation of its region, the fit's error, its two corner vertices and whether
 * its deformed region stays inside the face (touches neither the face border nor the rest of the head).
 */
final class TemplateSlot {
    final FeatureTemplate live;
    final double[] fitted;
    final Map<String, int[]> contour;
    final TemplateApplier applier;
    final TemplateFitter.Result fit;
    final int[] corners;
    final boolean insideFace;

    TemplateSlot(FeatureTemplate live, Map<String, int[]> contour, TemplateApplier applier, TemplateFitter.Result fit,
            int[] corners, boolean insideFace) {
        this.live = live;
        this.fitted = live.parameters();
        this.contour = contour;
        this.applier = applier;
        this.fit = fit;
        this.corners = corners;
        this.insideFace = insideFace;
    }
}
