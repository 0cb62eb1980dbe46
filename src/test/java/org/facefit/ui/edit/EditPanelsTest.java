package org.facefit.ui.edit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.TexturePoint;
import org.facefit.mapping.MappingSession;
import org.junit.jupiter.api.Test;

/**
 * The Swing panels of the editor without a window (headless): synthetic AWT mouse events on the
 * texture panel, the table's selection, and the template spinners.
 */
class EditPanelsTest {
    /** Round-off of the panel's affine transform (texture pixels). */
    static final double TOL_TRANSFORM = 1e-9;
    static final double TOL_PARAMS = 1e-12;

    @Test
    void wheelZoomKeepsThePointUnderTheCursorAndClicksAreSubPixel() {
        EditFixture f = new EditFixture();
        TexturePanel panel = new TexturePanel(f.controller);
        panel.setSize(400, 400);
        panel.setImage(new BufferedImage(EditFixture.TEXTURE, EditFixture.TEXTURE, BufferedImage.TYPE_INT_RGB));
        panel.fit();
        Point2D under = panel.toTexture(123, 77);
        panel.zoomAbout(123, 77, 6.5);
        Point2D still = panel.toTexture(123, 77);
        assertEquals(under.getX(), still.getX(), TOL_TRANSFORM);
        assertEquals(under.getY(), still.getY(), TOL_TRANSFORM);
        assertEquals(EditController.POINT_PICK_RADIUS / panel.scale(), f.controller.texturePickRadius(), TOL_TRANSFORM,
                "the pick radius stays 8 screen pixels");

        // Grab texture point of a control correspondence and drag it by 3 screen pixels = 3/scale texture pixels.
        Correspondence c = f.model.correspondences().byId(f.model.session().controlIds()[2]);
        Point2D at = panel.toComponent(c.texture().x(), c.texture().y());
        int x = (int) Math.round(at.getX()), y = (int) Math.round(at.getY());
        panel.dispatchEvent(mouse(panel, MouseEvent.MOUSE_PRESSED, x, y, InputEvent.BUTTON1_DOWN_MASK));
        assertEquals(c.id(), f.controller.selectedId());
        assertInstanceOf(DragTexturePointState.class, f.controller.textureState());
        f.controller.textureState().moveMouse(panel.toTexture(x + 3, y).getX(), panel.toTexture(x + 3, y).getY(), 0);
        panel.dispatchEvent(mouse(panel, MouseEvent.MOUSE_RELEASED, x + 3, y, 0));
        TexturePoint moved = f.model.correspondences().byId(c.id()).texture();
        assertEquals(c.texture().x() + 3 / panel.scale(), moved.x(), TOL_TRANSFORM, "a sub-pixel move of the texture point");
        assertEquals(c.texture().y(), moved.y(), TOL_TRANSFORM);
        assertEquals(1, f.undo.postedCount());
    }

    @Test
    void tableSelectionAndControllerSelectionFollowEachOther() {
        EditFixture f = new EditFixture();
        CorrespondenceList list = new CorrespondenceList(f.controller);
        assertEquals(f.model.correspondences().size(), list.getRowCount());
        list.setRowSelectionInterval(5, 5);
        assertEquals(f.model.correspondences().get(5).id(), f.controller.selectedId());
        f.controller.select(f.model.correspondences().get(9).id());
        assertEquals(9, list.getSelectedRow());
        assertTrue(((String) list.getValueAt(0, 2)).contains("mouth"), "the contour column names the contour");
        f.controller.deleteSelection();
        assertEquals(f.model.correspondences().size(), list.getRowCount(), "the table follows a deletion");
        f.undo.manager().undo();
        assertEquals(f.model.correspondences().size(), list.getRowCount());
    }

    @Test
    void spinnersShowTheSelectedCurveAndEditItsParameters() {
        EditFixture f = new EditFixture();
        TemplatePanel panel = new TemplatePanel(f.controller);
        f.controller.selectCurve(MappingSession.MOUTH, "middle1");
        double w = f.model.template(MappingSession.MOUTH).curve("middle1").w();
        assertEquals(w, ((Number) panel.spinnerW().getValue()).doubleValue(), TOL_PARAMS);
        panel.spinnerW().setValue(w + 0.005);
        assertEquals(w + 0.005, f.model.template(MappingSession.MOUTH).curve("middle1").w(), TOL_PARAMS);
        assertEquals(1, f.undo.postedCount(), "one edit per committed spinner value");
        panel.openToggle().doClick();
        assertTrue(!f.model.isOpen(MappingSession.MOUTH), "the toggle closes the mouth");
        f.undo.manager().undo();
        f.undo.manager().undo();
        assertEquals(w, ((Number) panel.spinnerW().getValue()).doubleValue(), TOL_PARAMS, "the spinner follows undo");
    }

    private static MouseEvent mouse(java.awt.Component c, int id, int x, int y, int mods) {
        return new MouseEvent(c, id, System.currentTimeMillis(), mods, x, y, 1, false, MouseEvent.BUTTON1);
    }
}
