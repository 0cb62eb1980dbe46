package org.facefit.ui.edit;

import javax.swing.undo.AbstractUndoableEdit;

/** The mouth opened or closed (five curves or the middle ones merged, §4.4). */
public final class OpenCloseEdit extends AbstractUndoableEdit {
    private final EditController controller;
    private final String template;
    private final boolean open;
    private final double[] before, after;

    /** {@code before}/{@code after}: the parameters in the closed resp. open form they had. */
    public OpenCloseEdit(EditController controller, String template, boolean open, double[] before, double[] after) {
        this.controller = controller;
        this.template = template;
        this.open = open;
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
        controller.model().setOpen(template, !open);
        controller.model().setTemplate(template, before);
        controller.keepCurveSelectionValid();
        controller.changed();
    }

    @Override
    public void redo() {
        super.redo();
        controller.model().setOpen(template, open);
        controller.model().setTemplate(template, after);
        controller.keepCurveSelectionValid();
        controller.changed();
    }

    @Override
    public String getPresentationName() { return (open ? "Open " : "Close ") + template; }
}
