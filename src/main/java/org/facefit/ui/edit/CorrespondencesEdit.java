package org.facefit.ui.edit;

import javax.swing.undo.AbstractUndoableEdit;

/** Adding or removing correspondences (and their place in the contours): restores a whole {@link Snapshot}. */
public final class CorrespondencesEdit extends AbstractUndoableEdit {
    private final String name;
    private final EditController controller;
    private final Snapshot before, after;

    public CorrespondencesEdit(String name, EditController controller, Snapshot before, Snapshot after) {
        this.name = name;
        this.controller = controller;
        this.before = before;
        this.after = after;
    }

    /** Not while slow mapping work runs in the background (it would race with the session). */
    @Override
    public boolean canUndo() { return super.canUndo() && !controller.isBusy(); }

    @Override
    public boolean canRedo() { return super.canRedo() && !controller.isBusy(); }

    @Override
    public void undo() {
        super.undo();
        before.restoreInto(controller.model());
        controller.changed();
    }

    @Override
    public void redo() {
        super.redo();
        after.restoreInto(controller.model());
        controller.changed();
    }

    @Override
    public String getPresentationName() { return name; }
}
