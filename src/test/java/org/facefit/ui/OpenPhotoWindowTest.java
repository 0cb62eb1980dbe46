package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Mesh;
import org.facefit.settings.Settings;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * File → Open texture during a session (Xvfb, OpenGL, frames read back from the view): while the new photo's mapping
 * is being made the view draws exactly the frame it drew before — the previous head, UVs and texture, caps included —
 * and the status bar says the mapping is being made; once it is ready the newly mapped head and the new photo's
 * rendering texture are shown together. The new photo is the portrait with its colours inverted, so any texel of it
 * drawn early changes the frame.
 */
@Tag("window")
class OpenPhotoWindowTest {
    static final long TIMEOUT_S = 120;
    /** Pixels of the held frame that may differ from the frame before the open: none (the same draw of the same data). */
    static final int HELD_DIFFERING_PIXELS = 0;
    /** Least share of the view's pixels the new photo changes once mapped (the head covers a third of the view). */
    static final double MIN_CHANGED_SHARE = 0.1;
    /** A pixel counts as changed when a channel moves by more than this (0–255). */
    static final int TOL_CHANNEL = 8;
    private static MainWindow window;

    @TempDir
    static Path dir;

    @AfterAll
    static void close() throws Exception {
        MainWindowFixture.close(window);
        System.clearProperty(Settings.RECOVERY_DIR);
    }

    @Test
    void theHeadKeepsItsTextureAndUvsUntilTheNewPhotosMappingIsReady() throws Exception {
        System.setProperty(Settings.RECOVERY_DIR, dir.resolve("recovery").toString());
        Robot robot = new Robot();
        window = MainWindowFixture.openMapped(TIMEOUT_S, robot);
        waitUntil(robot, () -> !window.editTools().preparing() && window.view().texture() != null, "the default project's mapping");
        Path inverted = dir.resolve("inverted.png");
        ImageIO.write(inverted(OnEdt.call(window::photo)), "png", inverted.toFile());

        CompletableFuture<Void> gate = new CompletableFuture<>();
        OnEdt.call(() -> {
            window.editTools().holdSessionsUntil(gate);
            window.view().setOverlays(List.of(), 1, List.of()); // the open drops the editor's overlays too
            return null;
        });
        Mesh mesh0 = OnEdt.call(() -> window.view().mesh());
        double[] uv0 = OnEdt.call(() -> mesh0.texCoords().clone());
        BufferedImage texture0 = OnEdt.call(() -> window.view().texture());
        BufferedImage before = OnEdt.call(() -> window.view().snapshot());

        OnEdt.call(() -> window.openTexture(inverted)).get(TIMEOUT_S, TimeUnit.SECONDS);
        waitUntil(robot, () -> window.textureName().equals("inverted.png"), "the photo opened");
        assertTrue(OnEdt.call(() -> window.editTools().preparing()), "the new mapping is held at the gate");
        assertSame(texture0, OnEdt.call(() -> window.view().texture()), "the view was given the new photo before its mapping");
        assertSame(mesh0, OnEdt.call(() -> window.view().mesh()), "the view's head changed before the mapping was ready");
        assertArrayEquals(uv0, OnEdt.call(() -> window.view().mesh().texCoords().clone()), 0, "the shown UVs changed early");
        BufferedImage held = OnEdt.call(() -> window.view().snapshot());
        int differing = differing(before, held);
        if (differing > HELD_DIFFERING_PIXELS) {
            ImageIO.write(before, "png", MainWindowFixture.SHOTS.resolve("open-photo-before.png").toFile());
            ImageIO.write(held, "png", MainWindowFixture.SHOTS.resolve("open-photo-held.png").toFile());
            ImageIO.write(diff(before, held), "png", MainWindowFixture.SHOTS.resolve("open-photo-held-diff.png").toFile());
        }
        assertTrue(differing <= HELD_DIFFERING_PIXELS, differing + " pixels changed while the mapping was made "
                + "(target/screenshots/open-photo-held*.png)");
        String status = OnEdt.call(() -> window.status().messageText());
        assertTrue(status.startsWith(MainWindow.MAPPING_NOTE) && OnEdt.call(() -> window.status().isBusy()), status);

        gate.complete(null);
        waitUntil(robot, () -> !window.editTools().preparing() && window.editTools().controller() != null, "the new mapping");
        MappingSession session = OnEdt.call(() -> window.document().mappingSession());
        assertSame(session.mesh(), OnEdt.call(() -> window.view().mesh()), "the view shows the new mapping's head");
        assertArrayEquals(session.uvs(), OnEdt.call(() -> window.view().mesh().texCoords().clone()), 0, "with its UVs");
        assertNotSame(texture0, OnEdt.call(() -> window.view().texture()), "and the new photo's texture");
        status = OnEdt.call(() -> window.status().messageText());
        assertTrue(status.startsWith(MainWindow.MAPPED_NOTE), status);
        OnEdt.call(() -> {
            window.view().setOverlays(List.of(), 1, List.of());
            return null;
        });
        BufferedImage after = OnEdt.call(() -> window.view().snapshot());
        ImageIO.write(after, "png", MainWindowFixture.SHOTS.resolve("open-photo-after.png").toFile());
        double changed = (double) differing(before, after) / (before.getWidth() * before.getHeight());
        assertTrue(changed >= MIN_CHANGED_SHARE, "the new photo changed " + changed + " of the view");
    }

    interface Check {
        boolean ok() throws Exception;
    }

    /** Polls {@code ok} on the event thread, letting the robot drain the event queue between looks. */
    static void waitUntil(Robot robot, Check ok, String what) throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(TIMEOUT_S);
        while (!OnEdt.call(ok::ok)) {
            assertTrue(System.nanoTime() < end, "timed out waiting for " + what);
            robot.waitForIdle();
        }
    }

    static BufferedImage inverted(BufferedImage src) {
        BufferedImage out = new BufferedImage(src.getWidth(), src.getHeight(), BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < src.getHeight(); y++) {
            for (int x = 0; x < src.getWidth(); x++) out.setRGB(x, y, ~src.getRGB(x, y) & 0xFFFFFF);
        }
        return out;
    }

    static int differing(BufferedImage a, BufferedImage b) {
        int n = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) if (channelDiff(a.getRGB(x, y), b.getRGB(x, y)) > TOL_CHANNEL) n++;
        }
        return n;
    }

    static int channelDiff(int p, int q) {
        int d = 0;
        for (int s = 0; s <= 16; s += 8) d = Math.max(d, Math.abs(((p >> s) & 255) - ((q >> s) & 255)));
        return d;
    }

    /** White where the frames differ, black elsewhere. */
    static BufferedImage diff(BufferedImage a, BufferedImage b) {
        BufferedImage d = new BufferedImage(a.getWidth(), a.getHeight(), BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) d.setRGB(x, y, channelDiff(a.getRGB(x, y), b.getRGB(x, y)) > TOL_CHANNEL ? 0xFFFFFF : 0);
        }
        return d;
    }
}
