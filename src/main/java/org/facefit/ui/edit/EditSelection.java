package org.facefit.ui.edit;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.template.FeatureTemplate;

/**
 * The editor's selection, which is not part of the document: the selected correspondence, a mesh
 * point waiting for its texture end, the active contour, the selected template curve, the depth-drag
 * switch, the mesh point drawn at its preview position during a drag and the template curves drawn
 * ahead of the mapping during a template drag. {@link EditController} owns one and tells its
 * listeners when it changes.
 */
final class EditSelection {
    private final EditModel model;
    private final List<Runnable> previewListeners = new CopyOnWriteArrayList<>();
    private int selectedId = -1;
    private SurfacePoint pending;
    private FeatureContour.Name activeContour;
    private String selectedTemplate, selectedCurve;
    private boolean depthDrag;
    /** A mesh point being dragged (drawn at the preview position until release), or -1. */
    private int previewId = -1;
    private SurfacePoint preview;
    private String previewTemplateName;
    private FeatureTemplate previewTemplate;

    /** Selects the first template's curve that the mapping binds to (for the mouth: middle1). */
    EditSelection(EditModel model) {
        this.model = model;
        if (!model.templateNames().isEmpty()) {
            selectedTemplate = model.templateNames().get(0);
            List<String> curves = model.template(selectedTemplate).curveNames();
            // middle1 bounds the mouth opening: the curve the mouth contour is bound to (MappingSession.fitTemplates).
            selectedCurve = curves.contains("middle1") ? "middle1" : curves.get(0);
        }
    }

    int selectedId() { return selectedId; }
    void select(int id) { selectedId = id; }

    SurfacePoint pending() { return pending; }
    void setPending(SurfacePoint p) { pending = p; }

    FeatureContour.Name activeContour() { return activeContour; }
    void setActiveContour(FeatureContour.Name c) { activeContour = c; }

    String selectedTemplate() { return selectedTemplate; }
    String selectedCurve() { return selectedCurve; }

    void selectCurve(String template, String curve) {
        selectedTemplate = template;
        selectedCurve = curve;
    }

    boolean depthDrag() { return depthDrag; }
    void setDepthDrag(boolean on) { depthDrag = on; }

    int previewId() { return previewId; }
    SurfacePoint preview() { return preview; }

    void setPreview(int id, SurfacePoint p) {
        previewId = id;
        preview = p;
    }

    /** Shows {@code copy} for {@code template} ahead of the mapping ({@code null}: ends the preview) and tells the preview listeners. */
    void setTemplatePreview(String template, FeatureTemplate copy) {
        previewTemplateName = copy == null ? null : template;
        previewTemplate = copy;
        for (Runnable l : previewListeners) l.run();
    }

    /** The template as drawn: the drag preview while one is shown, else the model's. */
    FeatureTemplate templateForDrawing(String name) {
        return name.equals(previewTemplateName) ? previewTemplate : model.template(name);
    }

    void addPreviewListener(Runnable l) { previewListeners.add(l); }

    /** After the mouth opened or closed: middle1/middle2 become middle and back; otherwise the first curve. */
    void keepCurveSelectionValid() {
        if (selectedTemplate == null || !model.templateNames().contains(selectedTemplate)) return;
        List<String> names = model.template(selectedTemplate).curveNames();
        if (names.contains(selectedCurve)) return;
        if (selectedCurve != null && selectedCurve.startsWith("middle") && names.contains("middle")) selectedCurve = "middle";
        else if ("middle".equals(selectedCurve) && names.contains("middle1")) selectedCurve = "middle1";
        else selectedCurve = names.get(0);
    }
}
