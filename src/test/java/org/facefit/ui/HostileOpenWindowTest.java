package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.EventQueue;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.facefit.cli.Main;
import org.facefit.ui.doc.Dialogs;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Hostile files opened in the app: each ends with the line the CLI prints for the same file (shown
 * where the headless dialog service puts errors: the status bar), the status bar is not left busy,
 * the project keeps its mesh, and a mesh without triangles gets no offer to re-attach points to it;
 * a cut JPEG is refused with the line {@code render --texture} prints, and a photo at the decoder's
 * pixel limit (8192 × 8192) opens.
 */
@Tag("window")
class HostileOpenWindowTest {
    static final long TIMEOUT_S = 60;

    @TempDir
    static Path dir;
    static MainWindow w;

    @BeforeAll
    static void open() throws Exception {
        Dialogs.use(Dialogs.headless());
        System.setProperty("facefit.recoveryDir", Files.createTempDirectory("facefit-recovery").toString());
        w = FaceFitApp.open(List.of());
        SourceChangesWindowTest.waitUntil(() -> SourceChangesWindowTest.on(
                () -> !w.document().project().correspondences().isEmpty() && w.photo() != null), "the default project");
    }

    @AfterAll
    static void close() throws Exception {
        if (w != null) EventQueue.invokeAndWait(w::dispose);
    }

    /** The last line {@code ./facefit info FILE} prints on stderr. */
    private static String cliLine(Path f) {
        java.io.ByteArrayOutputStream err = new java.io.ByteArrayOutputStream();
        Main.run(new String[] {"info", f.toString()}, new java.io.PrintStream(new java.io.ByteArrayOutputStream()),
                new java.io.PrintStream(err, true));
        String e = err.toString().strip();
        return e.substring(e.lastIndexOf('\n') + 1).replaceFirst("^facefit info: ", "");
    }

    private void assertRefused(Path f, String problem) throws Exception {
        String meshBefore = DocumentWindowTest.edt(() -> w.meshName());
        int pointsBefore = DocumentWindowTest.edt(() -> w.document().project().correspondences().size());
        try {
            DocumentWindowTest.edt(() -> w.openMesh(f)).get(TIMEOUT_S, TimeUnit.SECONDS);
            throw new AssertionError(f + " was read without an error");
        } catch (java.util.concurrent.ExecutionException expected) {
            assertTrue(expected.getCause().getMessage().contains(problem), expected.getCause().getMessage());
        }
        SourceChangesWindowTest.waitUntil(() -> SourceChangesWindowTest.on(() -> !w.status().isBusy()
                && w.status().messageText().contains(f.getFileName().toString()) && w.status().messageText().contains(problem)),
                "the error line for " + f.getFileName());
        String shown = DocumentWindowTest.edt(() -> w.status().messageText());
        assertTrue(shown.contains(problem), shown);
        assertFalse(shown.startsWith("Opening "), "status not stuck: " + shown);
        assertEquals(meshBefore, DocumentWindowTest.edt(() -> w.meshName()));
        assertEquals(pointsBefore, DocumentWindowTest.edt(() -> w.document().project().correspondences().size()));
    }

    /** The last line {@code ./facefit render --texture FILE} prints on stderr. */
    private static String cliTextureLine(Path f) {
        java.io.ByteArrayOutputStream err = new java.io.ByteArrayOutputStream();
        Main.run(new String[] {"render", "--texture", f.toString(), "--out", dir.resolve("cli.png").toString()},
                new java.io.PrintStream(new java.io.ByteArrayOutputStream()), new java.io.PrintStream(err, true));
        String e = err.toString().strip();
        return e.substring(e.lastIndexOf('\n') + 1).replaceFirst("^facefit render: ", "");
    }

    @Test
    void cutJpegGivesTheCliLine() throws Exception {
        java.awt.image.BufferedImage b = new java.awt.image.BufferedImage(320, 240, java.awt.image.BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < 240; y++) for (int x = 0; x < 320; x++) b.setRGB(x, y, (x & 0xFF) << 16 | (y & 0xFF) << 8 | (x * y & 0xFF));
        java.io.ByteArrayOutputStream bo = new java.io.ByteArrayOutputStream();
        javax.imageio.ImageIO.write(b, "jpeg", bo);
        byte[] all = bo.toByteArray();
        Path cut = Files.write(dir.resolve("cut.jpg"), java.util.Arrays.copyOf(all, all.length / 2));
        String photoBefore = DocumentWindowTest.edt(() -> w.document().project().textureSource());
        try {
            DocumentWindowTest.edt(() -> w.openTexture(cut)).get(TIMEOUT_S, TimeUnit.SECONDS);
            throw new AssertionError(cut + " was read without an error");
        } catch (java.util.concurrent.ExecutionException expected) {
            assertTrue(expected.getCause().getMessage().contains("truncated JPEG"), expected.getCause().getMessage());
        }
        String line = cliTextureLine(cut);
        SourceChangesWindowTest.waitUntil(() -> SourceChangesWindowTest.on(() -> !w.status().isBusy()
                && w.status().messageText().equals(line)), "the CLI's line for " + cut.getFileName() + ": " + line);
        assertEquals(photoBefore, DocumentWindowTest.edt(() -> w.document().project().textureSource()));
    }

    @Test
    void photoAtThePixelLimitOpens() throws Exception {
        int side = 8192;
        Path big = dir.resolve("big.png");
        try (var out = Files.newOutputStream(big)) {
            javax.imageio.ImageIO.write(new java.awt.image.BufferedImage(side, side, java.awt.image.BufferedImage.TYPE_BYTE_GRAY), "png", out);
        }
        java.awt.image.BufferedImage img = DocumentWindowTest.edt(() -> w.openTexture(big)).get(TIMEOUT_S, TimeUnit.SECONDS);
        assertEquals(side, img.getWidth());
        SourceChangesWindowTest.waitUntil(() -> SourceChangesWindowTest.on(() -> !w.status().isBusy() && w.photo() != null
                && w.photo().getWidth() == side), "the big photo shown, the status bar free");
        String shown = DocumentWindowTest.edt(() -> w.status().messageText());
        assertFalse(shown.startsWith("Opening "), "status not stuck: " + shown);
    }

    @Test
    void garbageObjGivesTheCliLine() throws Exception {
        Path garbage = Files.writeString(dir.resolve("bad.obj"), "# nothing here\n# at all\n");
        assertRefused(garbage, "no geometry");
        String shown = DocumentWindowTest.edt(() -> w.status().messageText());
        assertEquals(cliLine(garbage), shown);
    }

    @Test
    void pointCloudIsNotOfferedForReattaching() throws Exception {
        Path cloud = Files.writeString(dir.resolve("cloud.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
        assertRefused(cloud, "has no triangles");
    }

    @Test
    void absurdVertexIsRefused() throws Exception {
        Path huge = Files.writeString(dir.resolve("huge.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 1e300\nf 1 2 3\n");
        assertRefused(huge, "beyond");
    }
}
