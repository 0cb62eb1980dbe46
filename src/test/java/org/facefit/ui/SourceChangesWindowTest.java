package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import javax.imageio.ImageIO;
import org.facefit.correspond.Correspondence;
import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Subdivision;
import org.facefit.mesh.io.MeshIO;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.facefit.ui.doc.Dialogs;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * File → Open texture / Open mesh in the real window (Xvfb) change the project: its texture and mesh
 * references, the document's modified state, the mapping session (rebuilt), and Save writes the new
 * paths. A texture of half the size halves the texture points; the same head as an OBJ keeps the
 * correspondences; each is one undoable edit; a mesh of other topology asks, and Cancel changes nothing.
 */
@Tag("window")
class SourceChangesWindowTest {
    static final long TIMEOUT_S = 60;
    /** Poll interval of {@link #waitUntil} (each poll is one short call on the event thread). */
    static final long POLL_MS = 10;
    /** Texture points scaled by exactly 1/2: one multiplication, round-off only. */
    static final double TOL_SCALED_PX = 1e-12;

    @TempDir
    Path dir;

    static <T> T edt(Callable<T> c) throws Exception { return DocumentWindowTest.edt(c); }

    static void waitUntil(BooleanSupplier ok, String what) throws InterruptedException {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(TIMEOUT_S);
        while (!ok.getAsBoolean()) {
            if (System.nanoTime() > end) throw new AssertionError("timed out waiting for " + what);
            Thread.sleep(POLL_MS);
        }
    }

    static boolean on(Callable<Boolean> c) {
        try {
            return edt(c);
        } catch (Exception e) {
            throw new AssertionError(e);
        }
    }

    /** The editor's session once its build has finished (a build for the current mesh and texture). */
    static MappingSession session(MainWindow w) throws Exception {
        waitUntil(() -> on(() -> w.editTools().starting() != null && w.editTools().starting().isDone() && w.editTools().controller() != null), "the mapping session");
        return edt(() -> w.editTools().starting().get().session());
    }

    @Test
    void openTextureAndOpenMeshChangeTheProject() throws Exception {
        Dialogs.use(Dialogs.headless());
        System.setProperty("facefit.recoveryDir", dir.resolve("recovery").toString());
        MainWindow w = FaceFitApp.open(List.of());
        try {
            // the meshes to open later, written while the window loads the default project and maps it
            // (the same head as an OBJ file; a head of another topology)
            Path obj = dir.resolve("head.obj");
            MeshIO.write(EmbeddedData.genericHead(), obj);
            Path sub = dir.resolve("subdivided.obj");
            MeshIO.write(Subdivision.loop(EmbeddedData.genericHead(), 1), sub);
            waitUntil(() -> on(() -> !w.document().project().correspondences().isEmpty() && w.view().texture() != null), "the default project");
            session(w);
            List<Correspondence> start = edt(() -> w.document().project().correspondences().all());
            BufferedImage shown = edt(() -> w.photo()); // the photo (the 3D view shows its filled copy, made in the background)

            // a second PNG: the portrait at half its size
            int hw = shown.getWidth() / 2, hh = shown.getHeight() / 2;
            BufferedImage half = new BufferedImage(hw, hh, BufferedImage.TYPE_INT_RGB);
            Graphics2D g = half.createGraphics();
            g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
            g.drawImage(shown, 0, 0, hw, hh, null);
            g.dispose();
            Path png = dir.resolve("second.png");
            ImageIO.write(half, "png", png.toFile());
            double sx = (double) hw / shown.getWidth(), sy = (double) hh / shown.getHeight();

            edt(() -> w.openTexture(png)).get(TIMEOUT_S, TimeUnit.SECONDS);
            waitUntil(() -> on(() -> w.textureName().equals("second.png")), "the second texture shown");
            edt(() -> {
                Project p = w.document().project();
                assertEquals(png.toAbsolutePath().normalize(), p.resolve(p.textureSource()), "the project's texture is the new file");
                assertTrue(w.document().isDirty(), "the document is modified");
                assertTrue(w.getTitle().contains("(unsaved)"), w.getTitle());
                for (Correspondence c : start) {
                    Correspondence now = p.correspondences().byId(c.id());
                    assertEquals(c.texture().x() * sx, now.texture().x(), TOL_SCALED_PX, "texture points follow the new size");
                    assertEquals(c.texture().y() * sy, now.texture().y(), TOL_SCALED_PX);
                    assertEquals(c.mesh(), now.mesh());
                }
                return null;
            });
            assertEquals(hw, session(w).textureWidth(), "the session is rebuilt for the new texture");

            // one undoable edit: undo brings back the previous texture, its points and its session; redo again
            String source0 = Project.EMBEDDED_PORTRAIT;
            edt(() -> { assertTrue(w.document().canUndo()); w.document().undo(); return null; });
            edt(() -> {
                assertEquals(source0, w.document().project().textureSource());
                assertEquals(start, w.document().project().correspondences().all(), "undo restores the texture points");
                assertEquals(shown, w.photo(), "undo brings back the photo");
                return null;
            });
            assertEquals(shown.getWidth(), session(w).textureWidth());
            edt(() -> { w.document().redo(); return null; });
            edt(() -> { assertEquals("second.png", w.textureName()); return null; });
            MappingSession s1 = session(w);
            assertEquals(hw, s1.textureWidth());

            // the same head as an OBJ file: same vertices and triangles, the points stay
            List<Correspondence> beforeMesh = edt(() -> w.document().project().correspondences().all());
            edt(() -> w.openMesh(obj)).get(TIMEOUT_S, TimeUnit.SECONDS);
            waitUntil(() -> on(() -> w.meshName().equals("head.obj")), "the OBJ head shown");
            edt(() -> {
                Project p = w.document().project();
                assertEquals(obj.toAbsolutePath().normalize(), p.resolve(p.meshSource()), "the project's mesh is the new file");
                assertEquals(beforeMesh, p.correspondences().all(), "the same head keeps every correspondence");
                assertTrue(w.document().isDirty());
                return null;
            });
            MappingSession s2 = session(w);
            assertTrue(s2 != s1 && s2.mesh().vertexCount() == EmbeddedData.genericHead().vertexCount(), "a session on the opened mesh");
            edt(() -> { w.document().undo(); return null; });
            edt(() -> { assertEquals(Project.EMBEDDED_HEAD, w.document().project().meshSource(), "undo: the previous mesh"); return null; });
            edt(() -> { w.document().redo(); return null; });
            edt(() -> { assertEquals("head.obj", w.meshName()); return null; });
            session(w);

            // another topology: the prompt's Cancel leaves the project as it is
            String[] asked = {null};
            edt(() -> { w.sourceChanges().setMeshPrompt((o, m) -> { asked[0] = m; return SourceChanges.MeshChoice.CANCEL; }); return null; });
            edt(() -> w.openMesh(sub)).get(TIMEOUT_S, TimeUnit.SECONDS);
            waitUntil(() -> asked[0] != null, "the topology question");
            waitUntil(() -> on(() -> w.status().messageText().contains("cancelled")), "the cancel message");
            assertTrue(asked[0].contains("vertices") && asked[0].contains("not valid"), asked[0]);
            edt(() -> {
                Project p = w.document().project();
                assertEquals(obj.toAbsolutePath().normalize(), p.resolve(p.meshSource()), "cancelled: the mesh stays");
                assertEquals("head.obj", w.meshName());
                assertEquals(beforeMesh, p.correspondences().all());
                return null;
            });

            // Save writes the new references
            Path saved = dir.resolve("changed.facefit.json");
            edt(() -> { w.document().saveAs(saved); return null; });
            Project read = ProjectIO.read(saved);
            assertEquals(obj.toAbsolutePath().normalize(), read.resolve(read.meshSource()));
            assertEquals(png.toAbsolutePath().normalize(), read.resolve(read.textureSource()));
            assertEquals(beforeMesh, read.correspondences().all());
            assertFalse(edt(() -> w.document().isDirty()));
        } finally {
            MainWindowFixture.dispose(w);
        }
    }
}
