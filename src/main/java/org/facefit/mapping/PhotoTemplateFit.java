package org.facefit.mapping;

import java.util.LinkedHashMap;
import java.util.Map;
import org.facefit.template.FeatureTemplate;
import org.facefit.template.TemplateFitter;
import org.joml.Vector3d;

/**
 * Template parameters read off the photo (the "with templates" adjustment of {@code ./facefit map},
 * FaceFit paper §4.4): each template's texture contour is taken into the template's plane — origin
 * at the midpoint of its texture corners, x along them, y up in the image — and scaled to mesh units
 * by the ratio of the 3D to the texture distance between the eye templates' centres (1:1 with the
 * fitted mouth width when there are not two eyes). Then L = half the scaled corner distance and, per
 * curve, w by the same linear least squares as {@link TemplateFitter} (w = Σφb/Σφ², φ = 1 − (a/L)²);
 * h (depth, not visible in a photo) is kept. Vertices of the lips' outline, whose feature points
 * are interior constraints rather than contour controls, are read where the map puts them.
 */
final class PhotoTemplateFit {
    private PhotoTemplateFit() {
    }

    /** Name → parameters of each template in {@code templates}; changes nothing. */
    static Map<String, double[]> parameters(TemplateSet templates, FaceMap map) {
        Map<String, double[]> out = new LinkedHashMap<>();
        double scale = Double.NaN;
        if (templates.has(MappingSession.LEFT_EYE) && templates.has(MappingSession.RIGHT_EYE)) {
            TemplateSlot left = templates.slot(MappingSession.LEFT_EYE), right = templates.slot(MappingSession.RIGHT_EYE);
            Vector3d cl = left.live.frame().centre(new Vector3d()), cr = right.live.frame().centre(new Vector3d());
            double[] tl = textureCornerMid(left, map), tr = textureCornerMid(right, map);
            scale = cl.distance(cr) / Math.hypot(tl[0] - tr[0], tl[1] - tr[1]);
        }
        for (Map.Entry<String, TemplateSlot> e : templates.slots().entrySet()) {
            out.put(e.getKey(), parameters(e.getValue(), map, scale));
        }
        return out;
    }

    private static double[] parameters(TemplateSlot s, FaceMap map, double scale) {
        double[] ta = map.texturePointOfVertex(s.corners[0]), tb = map.texturePointOfVertex(s.corners[1]);
        double dx = tb[0] - ta[0], dy = -(tb[1] - ta[1]);
        double len = Math.hypot(dx, dy);
        double sc = Double.isNaN(scale) ? s.fitted[0] / (len / 2) : scale;
        double ex = dx / len, ey = dy / len; // x axis; y axis = (-ey, ex)
        double ox = (ta[0] + tb[0]) / 2, oy = (ta[1] + tb[1]) / 2;
        FeatureTemplate t = s.live.copy();
        t.setOpen(true);
        t.setParameters(s.fitted);
        double l = sc * len / 2;
        t.setHalfWidth(l);
        for (Map.Entry<String, int[]> c : s.contour.entrySet()) {
            double num = 0, den = 0;
            for (int v : c.getValue()) {
                double[] tp = map.texturePointOrMapped(v);
                double px = tp[0] - ox, py = -(tp[1] - oy);
                double a = sc * (px * ex + py * ey), b = sc * (-px * ey + py * ex);
                double phi = 1 - (a / l) * (a / l);
                num += phi * b;
                den += phi * phi;
            }
            if (den > 0) t.setCurveHeights(c.getKey(), num / den, t.curve(c.getKey()).h());
        }
        t.setOpen(s.live.isOpen());
        return t.parameters();
    }

    private static double[] textureCornerMid(TemplateSlot s, FaceMap map) {
        double[] a = map.texturePointOfVertex(s.corners[0]), b = map.texturePointOfVertex(s.corners[1]);
        return new double[] {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2};
    }
}
