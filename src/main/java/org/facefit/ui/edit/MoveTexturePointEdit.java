package org.facefit.ui.edit;

import javax.swing.undo.AbstractUndoableEdit;
import org.facefit.correspond.TexturePoint;

/** A texture point moved (a drag or a re-association): undo and redo are cheap remaps. */
public final class MoveTexturePointEdit extends AbstractUndoableEdit {
    private final EditController controller;
    private final int id;
    private final TexturePoint before, after;

    public MoveTexturePointEdit(EditController controller, int id, TexturePoint before, TexturePoint after) {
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
        controller.model().moveTexturePoint(id, before);
        controller.changed();
    }

    @Override
    public void redo() {
        super.redo();
        controller.model().moveTexturePoint(id, after);
        controller.changed();
    }

    @Override
    public String getPresentationName() { return "Move texture point " + id; }
}
