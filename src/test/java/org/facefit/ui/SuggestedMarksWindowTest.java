package org.facefit.ui;

import static org.facefit.ui.SourceChangesWindowTest.edt;
import static org.facefit.ui.SourceChangesWindowTest.on;
import static org.facefit.ui.SourceChangesWindowTest.waitUntil;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Component;
import java.awt.EventQueue;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import org.facefit.correspond.Correspondence;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.facefit.render.OverlayPoint;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.doc.LongTask;
import org.facefit.ui.edit.EditController;
import org.facefit.ui.edit.EditMode;
import org.facefit.ui.edit.EditOverlays;
import org.facefit.ui.edit.Palette;
import org.facefit.ui.edit.SuggestedMarker;
import org.facefit.ui.edit.TexturePanel;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Suggested points in the real window (Xvfb, real models): drawn as dashed rings on the texture and
 * dimmed on the mesh until the operator drags them; a second Edit → Suggest points asks, keeps the
 * corrected point by default and replaces it when asked, each one undoable edit; the work runs off
 * the event thread and Cancel leaves the points alone; New from photo… marks every point.
 */
@Tag("window")
class SuggestedMarksWindowTest {
    /** How far the operator drags the point, screen pixels. */
    static final int DRAG_DX = 14, DRAG_DY = 9;
    /** Two runs of the models on the same photo give the same points to round-off. */
    static final double SAME_PX = 1e-3;
    /** Texture zoom for the drawing check: markers at their largest (6 screen pixels, 8 when selected). */
    static final double ZOOM = 8;
    /** Between the suggested marker's centre dot (2 px) and its dark rim (from 4.5 px); inside a filled disc. */
    static final double INSIDE_PX = 3;
    /** The two markers compared must not overlap at {@link #ZOOM}. */
    static final double MIN_APART_TEXELS = 2.5;
    /** The event thread answers within this while a suggestion runs (milliseconds; generous for a loaded machine). */
    static final long RESPONSIVE_MS = 1000;
    static final int RESPONSIVE_SAMPLES = 50;
    /** Where the window's picture goes, to be looked at. */
    static final Path SHOTS = Path.of("target", "suggested-marks");

    @TempDir
    Path dir;
    private MainWindow w;

    /**
     * The headless dialogs, except that Suggest points' question is answered with {@code answer} and
     * counted, and the unsaved-changes prompt with "Don't save".
     */
    static final class Answering implements Dialogs {
        int answer;
        final List<Object> asked = new ArrayList<>();

        @Override public boolean error(Component owner, String title, String message) {
            return Dialogs.headless().error(owner, title, message);
        }

        @Override public int choose(Component owner, String title, Object message, Object[] options, int initial, int type) {
            if (!title.equals("Suggest points")) return java.util.Arrays.asList(options).indexOf("Don't save");
            asked.add(message);
            return answer;
        }

        @Override public boolean confirm(Component owner, String title, String message) {
            return Dialogs.headless().confirm(owner, title, message);
        }
    }

    @AfterEach
    void close() throws Exception {
        if (w != null) MainWindowFixture.dispose(w);
    }

    private Answering open() throws Exception {
        Answering d = new Answering();
        Dialogs.use(d);
        System.setProperty("facefit.recoveryDir", dir.resolve("recovery").toString());
        w = FaceFitApp.open(List.of());
        SourceChangesWindowTest.session(w);
        return d;
    }

    private LongTask<?> suggest() throws Exception {
        LongTask<?> task = edt(() -> w.suggestPoints().run());
        assertNotNull(task, "the task started");
        // the event thread answers while the models load and run: the work is off it
        long worst = 0;
        int samples = 0;
        while (edt(task::outcome) == LongTask.Outcome.RUNNING && samples < RESPONSIVE_SAMPLES) {
            long t0 = System.nanoTime();
            EventQueue.invokeAndWait(() -> { });
            worst = Math.max(worst, System.nanoTime() - t0);
            samples++;
        }
        assertTrue(worst < RESPONSIVE_MS * 1_000_000L, "the event thread took " + worst / 1e6 + " ms to answer");
        waitUntil(() -> on(() -> task.outcome() != LongTask.Outcome.RUNNING && !w.editTools().controller().isBusy()), "the suggestion");
        return task;
    }

    private List<Correspondence> points() throws Exception {
        return edt(() -> w.editTools().controller().model().correspondences().all());
    }

    @Test
    void suggestedUntilTouchedAndCorrectedPointsKept() throws Exception {
        Answering dialogs = open();
        EditController c = edt(() -> w.editTools().controller());
        assertEquals(LongTask.Outcome.SUCCEEDED, suggest().outcome());
        assertTrue(dialogs.asked.isEmpty(), "nothing corrected yet: no question");
        List<Correspondence> suggested = points();
        assertEquals(suggested.size(), (int) edt(() -> c.suggestions().suggestedCount(suggested)), "every point suggested");

        // the operator drags one point on the texture
        TexturePanel tp = edt(() -> w.editTools().texturePanel());
        Correspondence k = suggested.get(0);
        Point2D at = edt(() -> tp.toComponent(k.texture().x(), k.texture().y()));
        int x = (int) Math.round(at.getX()), y = (int) Math.round(at.getY());
        assertNotNull(edt(() -> tp.getToolTipText(mouse(tp, MouseEvent.MOUSE_MOVED, x, y, 0))), "a tooltip over a suggested point");
        edt(() -> {
            tp.dispatchEvent(mouse(tp, MouseEvent.MOUSE_PRESSED, x, y, InputEvent.BUTTON1_DOWN_MASK));
            tp.dispatchEvent(mouse(tp, MouseEvent.MOUSE_DRAGGED, x + DRAG_DX / 2, y + DRAG_DY / 2, InputEvent.BUTTON1_DOWN_MASK));
            tp.dispatchEvent(mouse(tp, MouseEvent.MOUSE_DRAGGED, x + DRAG_DX, y + DRAG_DY, InputEvent.BUTTON1_DOWN_MASK));
            tp.dispatchEvent(mouse(tp, MouseEvent.MOUSE_RELEASED, x + DRAG_DX, y + DRAG_DY, 0));
            return null;
        });
        waitUntil(() -> on(() -> !c.isBusy()), "the drag's remap");
        Correspondence moved = points().get(0);
        assertNotEquals(k.texture(), moved.texture(), "the drag moved the point");
        assertFalse(edt(() -> c.suggestions().isSuggested(moved)), "a moved point is no longer suggested");
        assertTrue(edt(() -> c.suggestions().isCorrected(moved)), "it is corrected");
        Point2D now = edt(() -> tp.toComponent(moved.texture().x(), moved.texture().y()));
        assertNull(edt(() -> tp.getToolTipText(mouse(tp, MouseEvent.MOUSE_MOVED, (int) Math.round(now.getX()),
                (int) Math.round(now.getY()), 0))), "no tooltip over a corrected point");
        checkDrawing(tp, c, moved);

        // again: the question, answered "keep my corrected points"
        dialogs.answer = SuggestPoints.KEEP;
        suggest();
        assertEquals(1, dialogs.asked.size(), "asked once");
        List<Correspondence> kept = points();
        assertEquals(moved.texture(), kept.get(0).texture(), "the corrected point stays");
        for (int i = 1; i < kept.size(); i++) {
            assertEquals(suggested.get(i).texture().x(), kept.get(i).texture().x(), SAME_PX, "point " + i + " re-suggested");
            assertEquals(suggested.get(i).texture().y(), kept.get(i).texture().y(), SAME_PX, "point " + i + " re-suggested");
        }
        assertEquals(kept.size() - 1, (int) edt(() -> c.suggestions().suggestedCount(kept)));
        assertEquals("Undo Suggest points", edt(() -> w.document().undoPresentationName()));

        // "replace all": the corrected point goes back to the suggestion; one Undo restores points and marks
        dialogs.answer = SuggestPoints.REPLACE_ALL;
        suggest();
        List<Correspondence> replaced = points();
        assertEquals(suggested.get(0).texture().x(), replaced.get(0).texture().x(), SAME_PX, "replaced");
        assertEquals(replaced.size(), (int) edt(() -> c.suggestions().suggestedCount(replaced)));
        edt(() -> { w.document().undo(); return null; });
        waitUntil(() -> on(() -> !c.isBusy()), "undo");
        assertEquals(kept, points(), "one Undo puts every point back");
        Correspondence back = points().get(0);
        assertTrue(edt(() -> c.suggestions().isCorrected(back)), "and the marks: the point is corrected again");

        // "Cancel" in the question: nothing starts
        dialogs.answer = 2;
        assertNull(edt(() -> w.suggestPoints().run()), "cancelled at the question");
    }

    @Test
    void cancelLeavesThePointsAndNewFromPhotoMarksEveryPoint() throws Exception {
        open();
        List<Correspondence> before = points();
        LongTask<?> task = edt(() -> w.suggestPoints().run());
        edt(() -> { task.cancel(); return null; });
        waitUntil(() -> on(() -> task.outcome() != LongTask.Outcome.RUNNING), "the cancelled task");
        assertEquals(LongTask.Outcome.CANCELLED, edt(task::outcome));
        assertEquals(before, points(), "Cancel leaves the points");
        assertFalse(edt(() -> w.document().canUndo()), "and no edit");

        Path photo = dir.resolve("portrait.png");
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            Files.copy(in, photo);
        }
        LongTask<?> fromPhoto = edt(() -> w.documentFiles().newFromPhoto(photo));
        waitUntil(() -> on(() -> fromPhoto.outcome() != LongTask.Outcome.RUNNING), "new from photo");
        assertEquals(LongTask.Outcome.SUCCEEDED, edt(fromPhoto::outcome));
        // the session rebuilds for the new mesh and photo: wait until the shown points are all marked suggested
        int size = edt(() -> w.document().project().correspondences().size());
        waitUntil(() -> on(() -> {
            EditController k = w.editTools().controller();
            return k != null && k.isLive() && !k.isBusy() && k.suggestions().suggestedCount(k.model().correspondences().all()) == size;
        }), "every point of the new project shown as suggested");
        EditController c = edt(() -> w.editTools().controller());
        edt(() -> { w.editTools().setMode(EditMode.POINTS); return null; });
        int painted = edt(() -> w.view().diagnostics().paintCount());
        EventQueue.invokeAndWait(() -> w.view().repaint());
        waitUntil(() -> on(() -> w.view().diagnostics().paintCount() > painted), "a frame");
        Files.createDirectories(SHOTS);
        ImageIO.write(new Robot().createScreenCapture(edt(w::getBounds)), "png", SHOTS.resolve("new-from-photo.png").toFile());

        BufferedImage other = ImageFiles.toBufferedImage(ImageFiles.read(photo));
        edt(() -> { w.showTexture(other, "another photo.png"); return null; });
        List<Correspondence> same = edt(() -> w.document().project().correspondences().all());
        assertEquals(0, (int) edt(() -> w.suggestPoints().marks().suggestedCount(same)),
                "another photo: its points were not suggested on it");
        assertEquals(0, (int) edt(() -> c.suggestions().suggestedCount(same)), "the views share the window's marks");
        edt(() -> { w.documentFiles().newProject(); return null; });
        waitUntil(() -> on(() -> w.editTools().controller() != c), "the default project's session");
        List<Correspondence> fresh = edt(() -> w.document().project().correspondences().all());
        assertEquals(0, (int) edt(() -> w.suggestPoints().marks().suggestedCount(fresh)), "another project: nothing suggested");
    }

    /**
     * Zoomed in (markers at their largest): a filled disc for the corrected point, a hollow ring for the
     * nearest suggested one (the photo shows between its centre dot and its rim); on the mesh the
     * suggested one dimmed.
     */
    private void checkDrawing(TexturePanel tp, EditController c, Correspondence corrected) throws Exception {
        Correspondence near = null;
        for (Correspondence k : points()) {
            double d = Math.hypot(k.texture().x() - corrected.texture().x(), k.texture().y() - corrected.texture().y());
            boolean nearer = near == null || d < Math.hypot(near.texture().x() - corrected.texture().x(),
                    near.texture().y() - corrected.texture().y());
            if (k.id() != corrected.id() && d > MIN_APART_TEXELS && nearer) near = k;
        }
        Correspondence suggested = near;
        BufferedImage shot = edt(() -> {
            Point2D p = tp.toComponent(corrected.texture().x(), corrected.texture().y());
            tp.zoomAbout(p.getX(), p.getY(), ZOOM / tp.scale());
            BufferedImage img = new BufferedImage(tp.getWidth(), tp.getHeight(), BufferedImage.TYPE_INT_RGB);
            var g = img.createGraphics();
            tp.paint(g);
            g.dispose();
            return img;
        });
        Files.createDirectories(SHOTS);
        ImageFiles.writePng(ImageFiles.fromBufferedImage(shot), SHOTS.resolve("texture-panel.png"));
        int sel = edt(c::selectedId);
        int fillColour = corrected.id() == sel ? Palette.SELECTED : Palette.of(corrected.id());
        int ringColour = suggested.id() == sel ? Palette.SELECTED : Palette.of(suggested.id());
        assertEquals(fillColour, edt(() -> insidePixel(tp, shot, corrected)), "the corrected point is a filled disc");
        assertNotEquals(ringColour, edt(() -> insidePixel(tp, shot, suggested)), "the suggested point is hollow");
        edt(() -> { w.editTools().setMode(EditMode.POINTS); return null; });
        List<OverlayPoint> mesh = edt(() -> EditOverlays.points(c));
        assertEquals(fillColour, byLabel(mesh, corrected.id()).rgb(), "the corrected point in its colour on the mesh");
        assertEquals(SuggestedMarker.dimmed(ringColour), byLabel(mesh, suggested.id()).rgb(), "the suggested one dimmed");
    }

    private static OverlayPoint byLabel(List<OverlayPoint> pts, int id) {
        for (OverlayPoint p : pts) if (p.label() == id) return p;
        throw new AssertionError("no marker for point " + id);
    }

    /** The pixel {@link #INSIDE_PX} left of a marker's centre (its label is up and to the right). */
    private static int insidePixel(TexturePanel tp, BufferedImage shot, Correspondence k) {
        Point2D p = tp.toComponent(k.texture().x(), k.texture().y());
        return shot.getRGB((int) Math.round(p.getX() - INSIDE_PX), (int) Math.round(p.getY())) & 0xFFFFFF;
    }

    private static MouseEvent mouse(Component c, int id, int x, int y, int mods) {
        int button = id == MouseEvent.MOUSE_PRESSED || id == MouseEvent.MOUSE_RELEASED ? MouseEvent.BUTTON1 : MouseEvent.NOBUTTON;
        return new MouseEvent(c, id, System.currentTimeMillis(), mods, x, y, 1, false, button);
    }
}
