package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.facefit.facespace.ReferenceModel;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.facefit.project.ProjectPainting;
import org.facefit.ui.doc.Dialogs;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A painted project opened in the main window (Xvfb, OpenGL): once its mapping is ready — the editor gives the view the
 * head's opening caps and its rendering texture in the background — the view still shows the painting, pixel for
 * pixel, on its own UVs and without the head's caps; Remove painting brings back the head with its caps.
 */
@Tag("window")
class PaintedProjectWindowTest {
    @TempDir
    Path dir;

    /** A painting of the standard face on the head's own UVs with a noisy 64 × 48 texture. */
    static ProjectPainting painting() throws Exception {
        Mesh ref = ReferenceModel.embedded().mesh();
        InterleavedU8 tex = new InterleavedU8(64, 48, 4);
        Random r = new Random(11);
        for (int i = 0; i < tex.data.length; i++) tex.data[i] = (byte) (i % 4 == 3 ? 255 : r.nextInt(256));
        return new ProjectPainting(Project.EMBEDDED_PORTRAIT, "standard face", "test", Map.of(), ref.positions().clone(),
                ref.texCoords().clone(), ref.triangleTexCoords().clone(), ImageFiles.pngBytes(tex));
    }

    @Test
    void theOpenedPaintingStaysShownWhenTheMappingIsReady() throws Exception {
        Dialogs.use(Dialogs.headless());
        System.setProperty("facefit.recoveryDir", dir.resolve("recovery").toString());
        MainWindow w = FaceFitApp.open(List.of());
        try {
            SourceChangesWindowTest.waitUntil(() -> SourceChangesWindowTest.on(() -> w.view().texture() != null), "the default project");
            SourceChangesWindowTest.session(w);
            ProjectPainting p = painting();
            Project project = Project.defaultProject();
            project.setPainting(p);
            Path file = dir.resolve("painted.facefit.json");
            ProjectIO.write(project, file);
            assertTrue(SourceChangesWindowTest.edt(() -> w.documentFiles().open(file)));
            SourceChangesWindowTest.waitUntil(() -> SourceChangesWindowTest.on(() -> w.editTools().starting() != null
                    && w.editTools().starting().isDone() && w.editTools().controller() != null
                    && w.editTools().starting().get().session().project() == w.document().project()), "the opened project's mapping");
            int[] expected = pixels(ImageFiles.toBufferedImage(ImageFiles.read(new java.io.ByteArrayInputStream(p.png()), "png")));
            assertTrue(SourceChangesWindowTest.on(() -> w.headView().showsPainting()), "the painting is shown");
            assertArrayEquals(expected, SourceChangesWindowTest.edt(() -> pixels(w.view().texture())), "the painting's pixels");
            assertArrayEquals(p.uv(), SourceChangesWindowTest.edt(() -> w.view().mesh().texCoords()), "on the painting's UVs");
            assertFalse(SourceChangesWindowTest.on(() -> w.view().hasCaps()), "without the head's caps");
            SourceChangesWindowTest.edt(() -> {
                w.paintMenu().removePainting();
                return null;
            });
            assertFalse(SourceChangesWindowTest.on(() -> w.headView().showsPainting()));
            assertTrue(SourceChangesWindowTest.on(() -> w.view().hasCaps()), "the head has its caps again");
            assertTrue(SourceChangesWindowTest.on(() -> w.document().project().painting().isEmpty()));
        } finally {
            MainWindowFixture.dispose(w);
        }
    }

    static int[] pixels(BufferedImage img) {
        return img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth());
    }
}
