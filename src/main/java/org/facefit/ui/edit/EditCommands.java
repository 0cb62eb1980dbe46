package org.facefit.ui.edit;

import java.util.List;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.TexturePoint;
import org.facefit.template.FeatureTemplate;

/**
 * The {@link EditController}'s commands from menus, keys and spinners (not mouse gestures): each changes
 * the {@link EditModel} at once and posts one undoable edit, or reports in one line why it cannot.
 */
final class EditCommands {
    private final EditController controller;
    private final EditModel model;
    private final EditSelection selection;

    EditCommands(EditController controller, EditModel model, EditSelection selection) {
        this.controller = controller;
        this.model = model;
        this.selection = selection;
    }

    /**
     * Moves the texture points of the given correspondences at once (Edit → Suggest points) and marks
     * them suggested ({@link SuggestionMarks}): one re-map, one undoable edit that puts back the points
     * and the marks. Ids that no longer exist are skipped. Returns how many moved.
     */
    int suggestTexturePoints(String name, java.util.Map<Integer, TexturePoint> points) {
        if (controller.isBusy()) { controller.report("Busy finishing the last change: try again in a moment"); return 0; }
        Snapshot before = Snapshot.of(model);
        java.util.Map<Integer, Correspondence> marksBefore = controller.suggestions().state();
        List<Correspondence> moved = new java.util.ArrayList<>();
        int n = 0;
        for (Correspondence c : model.correspondences().all()) {
            TexturePoint p = points.get(c.id());
            if (p != null) n++;
            moved.add(p == null ? c : c.withTexture(p));
        }
        if (n == 0) return 0;
        model.restore(moved, model.contours());
        java.util.Map<Integer, Correspondence> marks = new java.util.HashMap<>(marksBefore);
        for (Correspondence c : model.correspondences().all()) if (points.containsKey(c.id())) marks.put(c.id(), c);
        controller.suggestions().restore(marks);
        controller.post(new SuggestEdit(name, controller, new SuggestEdit.State(before, marksBefore),
                new SuggestEdit.State(Snapshot.of(model), marks)));
        return n;
    }

    /** Deletes the selected correspondence (one undoable edit). */
    void deleteSelection() {
        int id = selection.selectedId();
        if (id < 0 || !model.correspondences().contains(id)) return;
        Snapshot before = Snapshot.of(model);
        try {
            model.removeCorrespondence(id);
        } catch (IllegalArgumentException e) {
            controller.report("Cannot delete point " + id + ": " + e.getMessage());
            return;
        }
        selection.select(-1);
        controller.post(new CorrespondencesEdit("Delete point", controller, before, Snapshot.of(model)));
    }

    /** Sets one named parameter of a template outside a drag (a spinner): one undoable edit. */
    void setTemplateParameter(String template, String parameter, double value) {
        if (controller.isBusy()) { controller.report("Busy finishing the last change: try again in a moment"); return; }
        FeatureTemplate t = model.template(template);
        double[] before = t.parameters();
        int k = t.parameterNames().indexOf(parameter);
        if (k < 0) throw new IllegalArgumentException("template " + template + " has no parameter " + parameter);
        if (before[k] == value) return;
        double[] after = before.clone();
        after[k] = value;
        try {
            model.setTemplate(template, after);
        } catch (IllegalArgumentException e) {
            model.setTemplate(template, before);
            controller.report(e.getMessage());
            return;
        }
        controller.post(new TemplateEdit("Change " + parameter, controller, template, before, after));
    }

    /** Opens or closes a template (the mouth): one undoable edit. */
    void setOpen(String template, boolean open) {
        if (model.isOpen(template) == open) return;
        double[] before = model.template(template).parameters();
        model.setOpen(template, open);
        selection.keepCurveSelectionValid();
        controller.post(new OpenCloseEdit(controller, template, open, before, model.template(template).parameters()));
    }
}
