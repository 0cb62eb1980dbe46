package org.facefit.ui.edit;

import java.awt.event.InputEvent;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.TexturePoint;

/**
 * The texture panel, no button held (coordinates in texture pixels, sub-pixel). A press on a texture
 * point selects it and starts {@link DragTexturePointState}. With a mesh point waiting
 * ({@link EditController#pending()}), a press completes the correspondence: it is added (numbered) to
 * the list and to the active contour, after the selected point if that is in the contour, else at the
 * end. Ctrl+press with a selection re-associates the selected correspondence's texture end.
 */
public final class PickTexturePointState extends EditState {
    public PickTexturePointState(EditController c) { super(c); }

    @Override
    public void pressMouse(double x, double y, int clickCount, int modifiers) {
        EditModel m = controller.model();
        boolean ctrl = (modifiers & InputEvent.CTRL_DOWN_MASK) != 0;
        TexturePoint p = new TexturePoint(x, y);
        int sel = controller.selectedId();
        if (ctrl && sel >= 0 && m.correspondences().contains(sel)) {
            TexturePoint before = m.correspondences().byId(sel).texture();
            m.moveTexturePoint(sel, p);
            m.endDrag(); // a one-step move: settle it (untangle) like the release of a drag
            controller.post(new MoveTexturePointEdit(controller, sel, before, p));
            controller.changed();
            return;
        }
        if (controller.pending() != null) {
            Snapshot before = Snapshot.of(m);
            FeatureContour.Name contour = controller.activeContour();
            int position = insertPosition(m, contour, sel);
            Correspondence c = m.addCorrespondence(controller.pending(), p, "", contour, position);
            controller.setPending(null);
            controller.select(c.id());
            controller.post(new CorrespondencesEdit("Add point " + c.id(), controller, before, Snapshot.of(m)));
            if (m.problem() != null) {
                controller.report("Point " + c.id() + " added, but the mapping fails: " + m.problem() + " (Ctrl+Z undoes)");
            }
            return;
        }
        int id = controller.texturePointAt(x, y);
        if (id >= 0) {
            controller.select(id);
            controller.setTextureState(new DragTexturePointState(controller, id, x, y));
        }
    }

    /** After the selected point when it is in the contour, else at the end. */
    static int insertPosition(EditModel m, FeatureContour.Name contour, int selected) {
        if (contour == null) return -1;
        for (FeatureContour c : m.contours()) {
            if (c.name() == contour) {
                int k = c.ids().indexOf(selected);
                return k >= 0 ? k + 1 : c.size();
            }
        }
        return 0;
    }

    @Override
    public void escape() { controller.setPending(null); }

    @Override
    public void deleteSelection() { controller.deleteSelection(); }
}
