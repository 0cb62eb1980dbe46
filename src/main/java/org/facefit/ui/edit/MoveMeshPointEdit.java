package org.facefit.ui.edit;

import javax.swing.undo.AbstractUndoableEdit;
import org.facefit.correspond.SurfacePoint;

/** A feature point moved on the mesh: undo and redo re-precompute the mapping. */
public final class MoveMeshPointEdit extends AbstractUndoableEdit {
    private final EditController controller;
    private final int id;
    private final SurfacePoint before, after;

    public MoveMeshPointEdit(EditController controller, int id, SurfacePoint before, SurfacePoint after) {
        this.controller = controller;
        this.id = id;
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
        controller.model().moveMeshPoint(id, before);
        controller.changed();
    }

    @Override
    public void redo() {
        super.redo();
        controller.model().moveMeshPoint(id, after);
        controller.changed();
    }

    @Override
    public String getPresentationName() { return "Move mesh point " + id; }
}
