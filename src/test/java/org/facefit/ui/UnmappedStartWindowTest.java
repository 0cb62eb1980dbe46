package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.io.InputStream;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.facefit.settings.Settings;
import org.facefit.ui.doc.Dialogs;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * A start with no mapping of the photo at all (neither cached nor bundled): the head is drawn untextured, never
 * the photo on the head's own UVs, and textured once the editor's mapping is ready — with the mapped UVs.
 */
@Tag("window")
class UnmappedStartWindowTest {
    /** The longest wait for the first frame and for the mapping, seconds. */
    static final long TIMEOUT_S = 120;
    private static MainWindow window;

    @AfterAll
    static void close() throws Exception {
        MainWindowFixture.close(window);
    }

    @Test
    void untexturedUntilMappedThenTexturedOnTheMappedUvs() throws Exception {
        Dialogs.use(Dialogs.headless());
        System.setProperty(Settings.THEME, "light");
        Mesh raw = EmbeddedData.genericHead();
        double[] rawUv = raw.texCoords().clone();
        window = FaceFitApp.open(List.of(), () -> {
            try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
                BufferedImage photo = ImageFiles.toBufferedImage(ImageFiles.read(in, "embedded photo"));
                return new FaceFitApp.Defaults(EmbeddedData.genericHead(), photo, null, false);
            } catch (java.io.IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
        });
        assertTrue(window.view().diagnostics().firstPaint().await(TIMEOUT_S, TimeUnit.SECONDS), "the head was never drawn");
        BufferedImage first = OnEdt.call(() -> window.view().texture());
        boolean mappedYet = OnEdt.call(() -> window.editTools().controller() != null);
        if (!mappedYet) assertNull(first, "the photo was drawn on the head's own UVs before any mapping of it");
        Robot robot = new Robot();
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(TIMEOUT_S);
        while (OnEdt.call(() -> window.view().texture() == null)) {
            assertTrue(System.nanoTime() < end, "the head stayed untextured after the mapping");
            robot.waitForIdle();
        }
        double[] shownUv = OnEdt.call(() -> window.view().mesh().texCoords().clone());
        double[] mapped = OnEdt.call(() -> window.document().mappingSession().uvs());
        assertTrue(shownUv.length == mapped.length, "the textured head does not carry per-vertex mapped UVs");
        assertArrayEquals(mapped, shownUv, 1e-12, "the textured head's UVs are not the mapping's");
        double moved = 0;
        for (int k = 0; k < Math.min(rawUv.length, shownUv.length); k++) moved = Math.max(moved, Math.abs(rawUv[k] - shownUv[k]));
        assertTrue(rawUv.length != shownUv.length || moved > 0.01, "the textured head still has its own UVs");
    }
}
