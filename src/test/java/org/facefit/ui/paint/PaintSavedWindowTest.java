package org.facefit.ui.paint;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.facefit.craft.CraftState;
import org.facefit.facespace.ReferenceModel;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.facefit.paint.job.PaintExamples;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.facefit.project.ProjectPainting;
import org.facefit.ui.OnEdt;
import org.facefit.ui.doc.Autosave;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.doc.ProjectDocument;
import org.facefit.ui.doc.RecoveryStore;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The painting kept in the project (Xvfb): the project's crafted face painted, saved, opened again and restored from
 * the autosave's recovery copy — each time the same texture pixels, face and UVs on the view; undo and Remove painting.
 */
@Tag("window")
class PaintSavedWindowTest {
    static final long WAIT_S = 180;
    /** How far the crafted face's nose tip is pulled forward, mesh units (decimetres): 4 mm. */
    static final double NOSE_PULL = 0.04;

    @TempDir
    Path dir;
    private PaintDialog dialog;

    @AfterEach
    void close() throws Exception {
        if (dialog != null) OnEdt.call(() -> {
            dialog.dispose();
            return null;
        });
    }

    /** The standard face with the vertices in front of the nose moved forward: a crafted face of the reference topology. */
    static CraftState craftedFace() {
        double[] p = ReferenceModel.embedded().mesh().positions().clone();
        double maxZ = Double.NEGATIVE_INFINITY;
        for (int i = 2; i < p.length; i += 3) maxZ = Math.max(maxZ, p[i]);
        for (int i = 2; i < p.length; i += 3) if (p[i] > maxZ - 0.1) p[i] += NOSE_PULL;
        return new CraftState(p, java.util.List.of());
    }

    @Test
    void aPaintingIsSavedReopenedAndRecoveredPixelForPixel() throws Exception {
        Dialogs.use(Dialogs.headless());
        Path photo = dir.resolve("example.png");
        ImageFiles.writePng(PaintExamples.photo(4), photo);
        Project start = Project.empty();
        CraftState crafted = craftedFace();
        start.setCraft(crafted);
        ProjectDocument doc = new ProjectDocument(start);
        PaintDialogWindowTest.HeldView view = new PaintDialogWindowTest.HeldView();
        PaintMenu menu = OnEdt.call(() -> new PaintMenu(null, view, doc, s -> { }));
        dialog = OnEdt.call(() -> {
            PaintDialog d = menu.openDialog();
            d.setSettings(PaintExamples.small(9));
            d.setExample(photo);
            d.start();
            return d;
        });
        assertTrue(dialog.ended().await(WAIT_S, TimeUnit.SECONDS));
        String status = OnEdt.call(dialog::statusText);
        ProjectPainting saved = doc.project().painting().orElseThrow(() -> new AssertionError(status));
        assertEquals("crafted face", saved.face(), "the project's crafted face is offered first");
        assertArrayEquals(crafted.positions(), saved.positions(), "the crafted face was painted");
        assertEquals(9L, saved.options().get("seed"));
        assertEquals(photo.toAbsolutePath().toString(), saved.example());
        int[] painted = pixels(view.texture);
        Mesh paintedMesh = view.mesh;

        Path file = dir.resolve("painted.facefit.json");
        OnEdt.call(() -> {
            doc.saveAs(file);
            return null;
        });
        Project savedProject = doc.project();
        assertEquals(photo.toAbsolutePath(), savedProject.resolve(savedProject.painting().orElseThrow().example()),
                "the example still names the photo from the project's folder");

        // Opened again in another document and view: the same pixels, face and UVs.
        ProjectDocument reopened = new ProjectDocument(Project.empty());
        PaintDialogWindowTest.HeldView view2 = new PaintDialogWindowTest.HeldView();
        OnEdt.call(() -> new PaintMenu(null, view2, reopened, s -> { }));
        OnEdt.call(() -> {
            reopened.replace(ProjectIO.read(file), file, false);
            return null;
        });
        assertSameShown(painted, paintedMesh, view2);

        // The autosave's recovery copy of the unsaved document restores it too.
        RecoveryStore store = new RecoveryStore(dir.resolve("recovery"));
        Autosave autosave = OnEdt.call(() -> new Autosave(reopened, store.openSession(), 3600, 1).start());
        OnEdt.call(() -> {
            reopened.changed("test");
            autosave.saveNow();
            return null;
        });
        autosave.flush();
        RecoveryStore.Entry entry = new RecoveryStore.Entry(autosave.session().id(), autosave.session().projectFile(),
                autosave.session().manifestFile(), file, null, "painted.facefit.json");
        Project recovered = store.read(entry);
        ProjectDocument restored = new ProjectDocument(Project.empty());
        PaintDialogWindowTest.HeldView view3 = new PaintDialogWindowTest.HeldView();
        OnEdt.call(() -> new PaintMenu(null, view3, restored, s -> { }));
        OnEdt.call(() -> {
            restored.replace(recovered, file, true);
            return null;
        });
        assertSameShown(painted, paintedMesh, view3);
        OnEdt.call(() -> {
            autosave.cleanExit();
            return null;
        });

        // Undo in the first document takes the painting out and shows the head; Remove painting alike, undoable.
        OnEdt.call(() -> {
            doc.undo();
            return null;
        });
        assertTrue(doc.project().painting().isEmpty());
        assertSame(view.head, view.mesh);
        PaintMenu menu2 = OnEdt.call(() -> new PaintMenu(null, view2, reopened, s -> { }));
        OnEdt.call(() -> {
            menu2.removePainting();
            return null;
        });
        assertTrue(reopened.project().painting().isEmpty());
        assertSame(view2.head, view2.mesh);
        OnEdt.call(() -> {
            reopened.undo();
            return null;
        });
        assertSameShown(painted, paintedMesh, view2);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ProjectIO.write(reopened.project(), out);
        assertTrue(out.size() > saved.png().length, "the texture is inside the project file");
        assertTrue(Files.size(file) < 4L * saved.png().length + 2_000_000, "the file holds the PNG once (base64) and the UVs");
    }

    private static void assertSameShown(int[] painted, Mesh paintedMesh, PaintDialogWindowTest.HeldView v) {
        assertNotNull(v.texture);
        assertArrayEquals(painted, pixels(v.texture), "texture pixels");
        assertArrayEquals(paintedMesh.positions(), v.mesh.positions(), "face positions");
        assertArrayEquals(paintedMesh.texCoords(), v.mesh.texCoords(), "paint-layout UVs");
        assertArrayEquals(paintedMesh.triangleTexCoords(), v.mesh.triangleTexCoords(), "UV corners");
        assertArrayEquals(paintedMesh.triangles(), v.mesh.triangles(), "triangles");
    }

    static int[] pixels(BufferedImage img) {
        return img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth());
    }
}
