package org.facefit.ui.edit;

import java.awt.event.InputEvent;
import org.facefit.correspond.SurfacePoint;

/**
 * {@link EditMode#POINTS} in the 3D view, no button held. A press on a feature point selects it and
 * starts {@link DragMeshPointState}; Ctrl+press with a selection re-associates the selected
 * correspondence's mesh end with the surface under the mouse; a press elsewhere on the surface places a
 * new mesh point that waits for its texture end (a click in the texture panel, {@link PickTexturePointState}).
 */
public final class PickMeshPointState extends EditState {
    public PickMeshPointState(EditController c) { super(c); }

    @Override
    public void pressMouse(double x, double y, int clickCount, int modifiers) {
        EditModel m = controller.model();
        boolean ctrl = (modifiers & InputEvent.CTRL_DOWN_MASK) != 0;
        if (!ctrl) {
            int id = controller.meshPointAt(x, y);
            if (id >= 0) {
                controller.select(id);
                controller.setViewState(new DragMeshPointState(controller, id));
                return;
            }
        }
        SurfacePoint p = controller.picker().pick(m.mesh(), controller.view(), x, y);
        if (p == null) return;
        int sel = controller.selectedId();
        if (ctrl && sel >= 0 && m.correspondences().contains(sel)) {
            SurfacePoint before = m.correspondences().byId(sel).mesh();
            controller.moveMeshPoint(sel, before, p);
        } else {
            controller.setPending(p);
        }
    }

    @Override
    public void escape() {
        controller.setPending(null);
    }

    @Override
    public void deleteSelection() {
        if (controller.pending() != null) controller.setPending(null);
        else controller.deleteSelection();
    }
}
