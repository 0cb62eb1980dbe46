package org.facefit.ui.edit;

import org.facefit.correspond.TexturePoint;

/**
 * Dragging a texture point: each move is a cheap remap ({@link EditModel#moveTexturePoint}, no
 * re-flattening), so the texture slides over the head live; release posts one {@link MoveTexturePointEdit}.
 * Escape puts the point back.
 */
public final class DragTexturePointState extends EditState {
    private final int id;
    private final TexturePoint start;
    private final double grabDx, grabDy;
    private TexturePoint current;

    /** (x, y): where the point was grabbed; it keeps its offset from the mouse. */
    public DragTexturePointState(EditController c, int id, double x, double y) {
        super(c);
        this.id = id;
        this.start = c.model().correspondences().byId(id).texture();
        this.grabDx = start.x() - x;
        this.grabDy = start.y() - y;
        this.current = start;
    }

    @Override
    public void enter() { controller.model().beginDrag(); }

    @Override
    public boolean isDragging() { return true; }

    @Override
    public void moveMouse(double x, double y, int modifiers) {
        current = new TexturePoint(x + grabDx, y + grabDy);
        controller.model().moveTexturePoint(id, current);
        controller.changed();
    }

    @Override
    public void releaseMouse(double x, double y, int modifiers) {
        controller.setTextureState(new PickTexturePointState(controller));
        TexturePoint end = current;
        // the views then show the settled (untangled) map, not the drag's preview
        controller.endDragInBackground(() -> {
            if (!end.equals(start)) controller.post(new MoveTexturePointEdit(controller, id, start, end));
        });
    }

    @Override
    public void escape() {
        controller.model().moveTexturePoint(id, start);
        controller.setTextureState(new PickTexturePointState(controller));
        controller.endDragInBackground(() -> { });
    }
}
