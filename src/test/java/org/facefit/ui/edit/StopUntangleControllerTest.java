package org.facefit.ui.edit;

import static org.junit.jupiter.api.Assertions.*;

import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import javax.swing.JPanel;
import org.facefit.curve.ParabolicCurve3D;
import org.facefit.mapping.MappingSession;
import org.joml.Vector3f;
import org.junit.jupiter.api.Test;

/**
 * A press while the end of a drag is still untangling (seconds on a 51k head) stops the untangle and
 * is then handled, instead of being dropped: synthetic mouse events through {@link EditMouse} (no
 * window), with a background whose jobs the test runs when it wants — so the press certainly comes
 * while the job waits.
 */
class StopUntangleControllerTest {
    /** Pixels the curve is dragged up. */
    static final double DRAG_PX = 12;

    /** Background jobs held until {@link #finish()}. */
    static final class HeldBackground implements Background {
        private Runnable work, done;

        @Override
        public void run(Runnable w, Runnable d) {
            assertNull(work, "one background job at a time");
            work = w;
            done = d;
        }

        boolean holding() { return work != null; }

        void finish() {
            Runnable w = work, d = done;
            work = done = null;
            w.run();
            d.run();
        }
    }

    private final JPanel source = new JPanel();

    private MouseEvent event(int id, double x, double y) {
        return new MouseEvent(source, id, System.currentTimeMillis(), InputEvent.BUTTON1_DOWN_MASK, (int) Math.round(x), (int) Math.round(y), 1, false, MouseEvent.BUTTON1);
    }

    private final EditFixture f = new EditFixture();
    private final EditController c = f.controller;
    private final HeldBackground bg = new HeldBackground();
    private final EditMouse mouse = new EditMouse(c, false, e -> new double[] {e.getX(), e.getY()}, () -> { });

    /** Template mode, the mouth's middle1 dragged up {@link #DRAG_PX} and released: its end (M, untangle) is held. */
    private void releasedDrag() {
        c.setBackground(bg);
        c.setMode(EditMode.TEMPLATE);
        ParabolicCurve3D curve = f.model.template(MappingSession.MOUTH).curve("middle1");
        Vector3f peak = EditControllerTest.peakOnScreen(f, curve);
        mouse.mousePressed(event(MouseEvent.MOUSE_PRESSED, peak.x, peak.y));
        assertInstanceOf(DragTemplateState.class, c.viewState());
        mouse.mouseDragged(event(MouseEvent.MOUSE_DRAGGED, peak.x, peak.y - DRAG_PX));
        flushMoves();
        mouse.mouseReleased(event(MouseEvent.MOUSE_RELEASED, peak.x, peak.y - DRAG_PX));
        assertTrue(c.isBusy() && bg.holding(), "the end of the drag runs in the background");
    }

    @Test
    void aPressDuringTheReleaseUntangleStopsItAndIsThenHandled() {
        releasedDrag();

        // the operator presses the curve again meanwhile: not yet handled
        Vector3f peak2 = EditControllerTest.peakOnScreen(f, f.model.template(MappingSession.MOUTH).curve("middle1"));
        mouse.mousePressed(event(MouseEvent.MOUSE_PRESSED, peak2.x, peak2.y));
        assertFalse(c.viewState() instanceof DragTemplateState, "the press waits for the background job");

        bg.finish();
        assertTrue(f.model.wasStopped(), "the untangle stopped early");
        assertFalse(f.model.isSettled(), "the linear map shows until the next untangle");
        assertFalse(c.isBusy());
        assertEquals(1, f.undo.postedCount(), "the first drag is still one edit");
        assertInstanceOf(DragTemplateState.class, c.viewState(), "then the press was handled: a second drag began");

        // the second drag's release untangles again, in full
        mouse.mouseDragged(event(MouseEvent.MOUSE_DRAGGED, peak2.x, peak2.y - DRAG_PX));
        flushMoves();
        mouse.mouseReleased(event(MouseEvent.MOUSE_RELEASED, peak2.x, peak2.y - DRAG_PX));
        assertTrue(bg.holding());
        bg.finish();
        assertFalse(f.model.wasStopped());
        assertTrue(f.model.isSettled(), "untangled after the second release");
        assertTrue(f.model.session().untangleResult().foldFree(), "fold-free again");
        assertEquals(2, f.undo.postedCount());
    }

    @Test
    void aClickDuringTheUntangleIsReplayedAndTheMappingSettlesAfterIt() {
        releasedDrag();

        // a click on empty background (press and release) while the job waits
        mouse.mousePressed(event(MouseEvent.MOUSE_PRESSED, 5, 5));
        mouse.mouseReleased(event(MouseEvent.MOUSE_RELEASED, 5, 5));
        bg.finish();
        assertTrue(f.model.wasStopped());
        assertInstanceOf(PickTemplateState.class, c.viewState(), "the click was replayed: press and release");
        assertTrue(c.isBusy() && bg.holding(), "after the replayed click the mapping settles in the background");
        bg.finish();
        assertTrue(f.model.isSettled());
        assertTrue(f.model.session().untangleResult().foldFree());
        assertEquals(1, f.undo.postedCount(), "the click posts no edit");
    }

    @Test
    void aPressOnTheOtherSurfaceSupersedesAndTheFirstMouseStillWorksAfterwards() {
        releasedDrag();
        EditMouse textureMouse = new EditMouse(c, true, e -> new double[] {e.getX(), e.getY()}, () -> { });
        mouse.mousePressed(event(MouseEvent.MOUSE_PRESSED, 5, 5));
        textureMouse.mousePressed(event(MouseEvent.MOUSE_PRESSED, 1, 1));
        textureMouse.mouseReleased(event(MouseEvent.MOUSE_RELEASED, 1, 1));
        bg.finish(); // the newest press (the texture panel's) is replayed, then a settle starts
        if (bg.holding()) bg.finish();
        assertFalse(c.isBusy());
        // the 3D view's mouse has a dropped deferral: its next click must be handled in full
        Vector3f peak = EditControllerTest.peakOnScreen(f, f.model.template(MappingSession.MOUTH).curve("middle1"));
        mouse.mousePressed(event(MouseEvent.MOUSE_PRESSED, peak.x, peak.y));
        assertInstanceOf(DragTemplateState.class, c.viewState());
        mouse.mouseReleased(event(MouseEvent.MOUSE_RELEASED, peak.x, peak.y));
        assertFalse(c.viewState() instanceof DragTemplateState, "the release reached the state");
    }

    /** EditMouse coalesces drags through the event queue: run what it queued. */
    private static void flushMoves() {
        try {
            java.awt.EventQueue.invokeAndWait(() -> { });
        } catch (Exception e) {
            throw new AssertionError(e);
        }
    }
}
