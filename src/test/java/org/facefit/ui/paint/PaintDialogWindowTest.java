package org.facefit.ui.paint;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.facefit.paint.job.PaintExamples;
import org.facefit.project.Project;
import org.facefit.teach.paint.PaintStage;
import org.facefit.ui.OnEdt;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.doc.ProjectDocument;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Paint from photo (Xvfb): Cancel stops the painting and changes nothing; a painting shows, undoes, redoes; its stages. */
@Tag("window")
class PaintDialogWindowTest {
    static final long WAIT_S = 120;

    /** A view that holds what it is given (the main window's GLView needs OpenGL). */
    static final class HeldView implements HeadView {
        final Mesh head = Mesh.of(new double[] {0, 0, 0, 1, 0, 0, 0, 1, 0}, new int[] {0, 1, 2});
        final BufferedImage headTexture = new BufferedImage(4, 4, BufferedImage.TYPE_INT_RGB);
        Mesh mesh = head;
        BufferedImage texture = headTexture;

        @Override public Mesh mesh() { return mesh; }

        @Override public BufferedImage texture() { return texture; }

        @Override public void showPainted(Mesh m, BufferedImage t) {
            mesh = m;
            texture = t;
        }

        @Override public void showHead() {
            mesh = head;
            texture = headTexture;
        }
    }

    @TempDir
    Path dir;
    private final HeldView view = new HeldView();
    private final ProjectDocument doc = new ProjectDocument(Project.empty());
    private PaintMenu menu;
    private PaintDialog dialog;

    @BeforeEach
    void open() throws Exception {
        Dialogs.use(Dialogs.headless());
        menu = OnEdt.call(() -> new PaintMenu(null, view, doc, s -> { }));
        dialog = OnEdt.call(menu::openDialog);
    }

    @AfterEach
    void close() throws Exception {
        OnEdt.call(() -> {
            dialog.dispose();
            return null;
        });
    }

    @Test
    void cancelStopsThePaintingAndNothingChanges() throws Exception {
        Mesh before = view.mesh;
        OnEdt.call(() -> {
            dialog.setExample(null);
            dialog.paintButton().doClick();
            return null;
        });
        assertTrue(dialog.firstProgress().await(WAIT_S, TimeUnit.SECONDS));
        assertTrue(OnEdt.call(dialog::running), "still painting at the first progress report");
        OnEdt.call(() -> {
            dialog.cancelButton().doClick();
            return null;
        });
        assertTrue(dialog.ended().await(WAIT_S, TimeUnit.SECONDS));
        assertEquals("Cancelled: nothing changed.", OnEdt.call(dialog::statusText));
        assertSame(before, view.mesh);
        assertFalse(doc.canUndo());
        assertTrue(OnEdt.call(() -> dialog.paintButton().isEnabled() && dialog.isShowing()));
    }

    @Test
    void aPaintingShowsOnTheHeadAndUndoes() throws Exception {
        Path photo = dir.resolve("example.png");
        ImageFiles.writePng(PaintExamples.photo(3), photo);
        Mesh before = view.mesh;
        OnEdt.call(() -> {
            dialog.setSettings(PaintExamples.small(5));
            dialog.setExample(photo);
            dialog.start();
            return null;
        });
        assertTrue(dialog.ended().await(WAIT_S, TimeUnit.SECONDS));
        assertTrue(OnEdt.call(dialog::statusText).startsWith("Painted 10 components"), OnEdt.call(dialog::statusText));
        assertEquals(3260, view.mesh.vertexCount());
        assertEquals(128, view.texture.getWidth());
        Mesh painted = view.mesh;
        assertTrue(doc.canUndo());
        OnEdt.call(() -> {
            doc.undo();
            return null;
        });
        assertSame(before, view.mesh);
        assertTrue(doc.project().painting().isEmpty(), "undo takes the painting out of the project");
        OnEdt.call(() -> {
            doc.redo();
            return null;
        });
        assertSame(painted, view.mesh);
        assertTrue(doc.project().painting().isPresent(), "redo puts it back");

        PaintStepperDialog st = OnEdt.call(menu::openStages);
        assertNotNull(st);
        assertEquals(51, st.steps());
        OnEdt.call(() -> {
            for (int i = 0; i < 5; i++) st.next();
            return null;
        });
        assertEquals(PaintStage.A, st.stage());
        assertEquals(5, st.step());
        OnEdt.call(() -> {
            st.show(st.steps() - 1);
            return null;
        });
        assertEquals(PaintStage.TEXTURE, st.stage());
        assertNotNull(OnEdt.call(st::pictureImage));
        List<Path> files = OnEdt.call(() -> st.export(dir.resolve("stages"), true));
        assertEquals(51, files.size());
        OnEdt.call(() -> {
            st.dispose();
            return null;
        });
    }

    @Test
    void aPhotoWithoutAFaceIsOneLine() throws Exception {
        Path noFace = dir.resolve("noise.png");
        ImageFiles.writePng(PaintExamples.noFace(1), noFace);
        OnEdt.call(() -> {
            dialog.setExample(noFace);
            dialog.start();
            return null;
        });
        assertTrue(dialog.ended().await(WAIT_S, TimeUnit.SECONDS));
        assertEquals(noFace.toAbsolutePath().normalize() + ": no face found (painting needs a face on the photo)",
                OnEdt.call(dialog::statusText));
        assertFalse(doc.canUndo());
    }
}
