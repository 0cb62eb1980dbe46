package org.facefit.ui.edit;

import java.util.Map;
import org.facefit.correspond.TexturePoint;

/** Several texture points moved together (the point set moved, scaled, rotated or aligned): one undo step. */
final class PointSetEdit extends ControllerEdit<Map<Integer, TexturePoint>> {
    private final String name;

    PointSetEdit(EditController controller, String name, Map<Integer, TexturePoint> before, Map<Integer, TexturePoint> after) {
        super(controller, Map.copyOf(before), Map.copyOf(after));
        this.name = name;
    }

    @Override
    protected void restore(Map<Integer, TexturePoint> value, boolean forward) {
        EditModel m = controller().model();
        value.forEach((id, p) -> { if (m.correspondences().contains(id)) m.moveTexturePoint(id, p); });
        m.endDrag();
    }

    @Override
    public String getPresentationName() { return name; }
}
