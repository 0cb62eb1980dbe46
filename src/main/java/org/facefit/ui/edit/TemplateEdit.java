package org.facefit.ui.edit;

import javax.swing.undo.AbstractUndoableEdit;

/** Template parameters changed (a drag or a spinner): undo/redo set them back and re-run the mapping. */
public final class TemplateEdit extends AbstractUndoableEdit {
    private final String name;
    private final EditController controller;
    private final String template;
    private final double[] before, after;

    public TemplateEdit(String name, EditController controller, String template, double[] before, double[] after) {
        this.name = name;
        this.controller = controller;
        this.template = template;
        this.before = before.clone();
        this.after = after.clone();
    }

    /** Not while slow mapping work runs in the background (it would race with the session). */
    @Override
    public boolean canUndo() { return super.canUndo() && !controller.isBusy(); }

    @Override
    public boolean canRedo() { return super.canRedo() && !controller.isBusy(); }

    @Override
    public void undo() {
        super.undo();
        controller.model().setTemplate(template, before);
        controller.changed();
    }

    @Override
    public void redo() {
        super.redo();
        controller.model().setTemplate(template, after);
        controller.changed();
    }

    public double[] before() { return before.clone(); }
    public double[] after() { return after.clone(); }

    @Override
    public String getPresentationName() { return name; }
}
