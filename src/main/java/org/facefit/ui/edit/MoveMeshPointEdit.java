package org.facefit.ui.edit;

import org.facefit.correspond.SurfacePoint;

/** A feature point moved on the mesh: undo and redo re-precompute the mapping. */
public final class MoveMeshPointEdit extends ControllerEdit<SurfacePoint> {
    private final int id;

    public MoveMeshPointEdit(EditController controller, int id, SurfacePoint before, SurfacePoint after) {
        super(controller, before, after);
        this.id = id;
    }

    @Override
    protected void restore(SurfacePoint value, boolean forward) { controller().model().moveMeshPoint(id, value); }

    @Override
    public String getPresentationName() { return "Move mesh point " + id; }
}
