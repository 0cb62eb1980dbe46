package org.facefit.ui.edit;

import org.facefit.correspond.TexturePoint;

/** A texture point moved (a drag or a re-association): undo and redo are cheap remaps. */
public final class MoveTexturePointEdit extends ControllerEdit<TexturePoint> {
    private final int id;

    public MoveTexturePointEdit(EditController controller, int id, TexturePoint before, TexturePoint after) {
        super(controller, before, after);
        this.id = id;
    }

    @Override
    protected void restore(TexturePoint value, boolean forward) {
        controller().model().moveTexturePoint(id, value);
        controller().model().endDrag();
    }

    @Override
    public String getPresentationName() { return "Move texture point " + id; }
}
