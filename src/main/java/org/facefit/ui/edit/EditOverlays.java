package org.facefit.ui.edit;

import java.util.ArrayList;
import java.util.List;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.SurfacePoint;
import org.facefit.curve.ParabolicCurve3D;
import org.facefit.render.OverlayPoint;
import org.facefit.render.Polyline;
import org.facefit.template.FeatureTemplate;

/** What the 3D view draws for the editor: numbered feature points and the template curves. */
public final class EditOverlays {
    /** Marker size in pixels. */
    public static final float POINT_DIAMETER = 9f;
    static final float CURVE_WIDTH = 2f, SELECTED_CURVE_WIDTH = 4f, HOVER_CURVE_WIDTH = 5f;

    private EditOverlays() { }

    /**
     * Each correspondence's mesh end in its colour, labelled with its id; the selection white, a pending
     * point orange, a suggested point not yet touched dimmed ({@link SuggestedMarker#dimmed}). None in
     * {@link EditMode#VIEW}: viewing shows the plain head.
     */
    public static List<OverlayPoint> points(EditController c) {
        EditModel m = c.model();
        List<OverlayPoint> out = new ArrayList<>();
        if (c.mode() == EditMode.VIEW) return out;
        double[] p = new double[3];
        for (Correspondence k : m.correspondences().all()) {
            SurfacePoint s = k.id() == c.previewId() && c.preview() != null ? c.preview() : k.mesh();
            s.position(m.mesh(), p);
            int rgb = k.id() == c.selectedId() ? Palette.SELECTED : Palette.of(k.id());
            if (c.suggestions().isSuggested(k)) rgb = SuggestedMarker.dimmed(rgb);
            out.add(new OverlayPoint(p[0], p[1], p[2], rgb, k.id()));
        }
        if (c.pending() != null) {
            c.pending().position(m.mesh(), p);
            out.add(new OverlayPoint(p[0], p[1], p[2], Palette.PENDING));
        }
        return out;
    }

    /** Template curves (only in template mode): the selected one wider and white, the one under the mouse yellow and on top. */
    public static List<Polyline> curves(EditController c) {
        List<Polyline> out = new ArrayList<>();
        if (c.mode() != EditMode.TEMPLATE) return out;
        EditModel m = c.model();
        for (String t : m.templateNames()) {
            FeatureTemplate tpl = c.templateForDrawing(t);
            List<String> names = tpl.curveNames();
            List<ParabolicCurve3D> curves = tpl.curves();
            for (int i = 0; i < curves.size(); i++) {
                boolean sel = t.equals(c.selectedTemplate()) && names.get(i).equals(c.selectedCurve());
                out.add(new Polyline(curves.get(i).sampleByArcLength(EditController.CURVE_SAMPLES),
                        sel ? Palette.SELECTED : Palette.CURVE, sel ? SELECTED_CURVE_WIDTH : CURVE_WIDTH, false, true));
            }
        }
        EditController.CurveHit h = c.hoverCurve();
        if (h != null && m.templateNames().contains(h.template())) {
            FeatureTemplate tpl = c.templateForDrawing(h.template());
            if (tpl.curveNames().contains(h.curve())) {
                out.add(new Polyline(tpl.curve(h.curve()).sampleByArcLength(EditController.CURVE_SAMPLES), Palette.HOVER,
                        HOVER_CURVE_WIDTH, false, true));
            }
        }
        return out;
    }
}
