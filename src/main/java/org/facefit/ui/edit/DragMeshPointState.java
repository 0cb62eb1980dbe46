package org.facefit.ui.edit;

import org.facefit.correspond.SurfacePoint;

/**
 * Dragging a feature point over the surface. The point is drawn at the picked position while the mouse
 * moves; on release the mapping is re-precomputed once (through {@link EditController#background()},
 * off the event thread in the app) and one {@link MoveMeshPointEdit} is posted. Escape cancels.
 */
public final class DragMeshPointState extends EditState {
    private final int id;
    private final SurfacePoint start;
    private SurfacePoint current;

    public DragMeshPointState(EditController c, int id) {
        super(c);
        this.id = id;
        this.start = c.model().correspondences().byId(id).mesh();
    }

    @Override
    public boolean isDragging() { return true; }

    @Override
    public void moveMouse(double x, double y, int modifiers) {
        SurfacePoint p = controller.picker().pick(controller.model().mesh(), controller.view(), x, y);
        if (p == null) return;
        current = p;
        controller.setPreview(id, p);
    }

    @Override
    public void releaseMouse(double x, double y, int modifiers) {
        SurfacePoint p = current;
        controller.setPreview(-1, null);
        controller.setViewState(controller.idleViewState());
        if (p == null || p.equals(start)) return;
        controller.moveMeshPoint(id, start, p);
    }

    @Override
    public void escape() {
        controller.setPreview(-1, null);
        controller.setViewState(controller.idleViewState());
    }
}
