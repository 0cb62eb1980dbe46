package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.*;

import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import org.facefit.render.Camera;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;
import org.facefit.ui.view.ViewMode;

/**
 * The real main window under Xvfb: opens it on the embedded head and photo, waits for the GL canvas
 * to draw, reads the screen back with {@link Robot} and checks what the canvas shows. Screenshots go
 * to target/screenshots/.
 */
@Tag("window")
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class MainWindowTest {
    /**
     * Sum of |ΔR|+|ΔG|+|ΔB| (0..765) above which a pixel is not the view's background. The background is
     * a vertical gradient, so each pixel is compared with the leftmost pixel of its row (which the
     * fitted head never reaches).
     */
    static final int TOL_BACKGROUND = 24;
    /** The head, seen from the front and fitted, covers at least this share of the canvas … */
    static final double MIN_HEAD_SHARE = 0.10;
    /** … and leaves at least this share as background around it. */
    static final double MIN_BACKGROUND_SHARE = 0.25;
    /** Shaded grey has little chroma: max−min channel below this for almost every head pixel. */
    static final int TOL_GREY_CHROMA = 30;
    static final double MIN_GREY_SHARE = 0.95;
    /** With a one-colour texture almost every head pixel takes that colour (edges are antialiased). */
    static final double MIN_TEXTURED_SHARE = 0.95;
    /** Mean per-pixel change (0..765) that counts as "the picture changed". */
    static final double MIN_MEAN_CHANGE = 10;
    static final double TOL_DEGREES = 1e-3;
    static final long PAINT_TIMEOUT_S = 30;

    static MainWindow window;
    static Robot robot;
    static final Path SHOTS = MainWindowFixture.SHOTS;

    @BeforeAll
    static void open() throws Exception {
        robot = new Robot();
        window = MainWindowFixture.open(PAINT_TIMEOUT_S);
    }

    @AfterAll
    static void close() throws Exception {
        MainWindowFixture.close(window);
    }

    @Test
    @Order(1)
    void defaultHeadIsDrawnTexturedInTheCanvas() throws Exception {
        BufferedImage shot = settleAndCaptureWindow("main-window.png");
        BufferedImage canvas = canvasPart(shot);
        double head = headShare(canvas);
        assertTrue(head >= MIN_HEAD_SHARE, "head covers " + head + " of the canvas");
        assertTrue(1 - head >= MIN_BACKGROUND_SHARE, "background left: " + (1 - head));
        // The centre of the canvas is the head, not background (the fit centres it).
        int cx = canvas.getWidth() / 2, cy = canvas.getHeight() / 2;
        assertTrue(differs(canvas.getRGB(cx, cy), canvas.getRGB(0, cy)), "centre pixel is background");
        // With the head's own (MakeHuman atlas) UVs the photo's grey shuttle lands on the face, so colour
        // is no test here; shadedMenuItemSwitchesToGreyShading and aTextureFileRecoloursTheHead check
        // that the texture is what is drawn.
        assertEquals(ViewMode.TEXTURED, on(() -> window.view().mode()));
        assertTrue(on(() -> window.status().meshText()).contains("3,260 vertices"));
        assertTrue(on(() -> window.status().textureText()).contains("512 × 512"));
    }

    @Test
    @Order(2)
    void shadedMenuItemSwitchesToGreyShading() throws Exception {
        BufferedImage before = canvasPart(settleAndCaptureWindow(null));
        clickViewItem("Shaded");
        assertEquals(ViewMode.SHADED, on(() -> window.view().mode()));
        BufferedImage after = canvasPart(settleAndCaptureWindow("main-window-shaded.png"));
        assertTrue(meanChange(before, after) > MIN_MEAN_CHANGE, "switching to shaded did not change the picture");
        double head = headShare(after);
        double grey = share(after, (p, bg) -> differs(p, bg) && chroma(p) < TOL_GREY_CHROMA) / head;
        assertTrue(grey >= MIN_GREY_SHARE, "shaded head is not grey: " + grey);
    }

    @Test
    @Order(3)
    void wireframeShowsMostlyBackgroundWithEdges() throws Exception {
        clickViewItem("Wireframe");
        BufferedImage wire = canvasPart(settleAndCaptureWindow("main-window-wireframe.png"));
        clickViewItem("Shaded");
        BufferedImage shaded = canvasPart(settleAndCaptureWindow(null));
        // Edges are thin: more background than in the filled, shaded picture, but not all of it.
        double wireHead = headShare(wire), shadedHead = headShare(shaded);
        assertTrue(wireHead < shadedHead, "wireframe " + wireHead + " vs shaded " + shadedHead);
        assertTrue(wireHead > 0, "no edges drawn");
        assertEquals(ViewMode.SHADED, on(() -> window.view().mode()));
    }

    @Test
    @Order(4)
    void presetsMoveTheCamera() throws Exception {
        clickViewItem("Side");
        assertEquals(Camera.Preset.LEFT_SIDE.yawDegrees(), yawDegrees(), TOL_DEGREES);
        BufferedImage side = canvasPart(settleAndCaptureWindow("main-window-side.png"));
        clickViewItem("Three-quarter");
        assertEquals(Camera.Preset.THREE_QUARTER.yawDegrees(), yawDegrees(), TOL_DEGREES);
        assertEquals(Camera.Preset.THREE_QUARTER.pitchDegrees(), Math.toDegrees(on(() -> window.view().camera().pitch())), TOL_DEGREES);
        clickViewItem("Front");
        assertEquals(0, yawDegrees(), TOL_DEGREES);
        assertEquals(0, Math.toDegrees(on(() -> window.view().camera().pitch())), TOL_DEGREES);
        BufferedImage front = canvasPart(settleAndCaptureWindow(null));
        assertTrue(meanChange(side, front) > MIN_MEAN_CHANGE, "side and front views look the same");
    }

    @Test
    @Order(5)
    void aTextureFileRecoloursTheHead(@TempDir Path dir) throws Exception {
        // A pure green texture: every head pixel must become green (lit), whatever the UVs.
        Path green = dir.resolve("green.png");
        BufferedImage g = new BufferedImage(64, 64, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < 64; y++) for (int x = 0; x < 64; x++) g.setRGB(x, y, 0x00C000);
        ImageIO.write(g, "png", green.toFile());
        on(() -> window.openTexture(green)).get(PAINT_TIMEOUT_S, TimeUnit.SECONDS);
        waitUntil(() -> on(() -> window.textureName()).equals("green.png"));
        // The head keeps its texture until the green texture's mapping is ready, then shows both together.
        waitUntil(() -> on(() -> !window.editTools().preparing() && window.view().texture() != null
                && window.view().texture().getWidth() == 64));
        assertEquals(ViewMode.TEXTURED, on(() -> window.view().mode()));
        BufferedImage shot = canvasPart(settleAndCaptureWindow("main-window-green.png"));
        double head = headShare(shot);
        double greenish = share(shot, (p, bg) -> differs(p, bg) && ((p >> 8) & 255) > 2 * ((p >> 16) & 255) + 10
                && ((p >> 8) & 255) > 2 * (p & 255) + 10) / head;
        assertTrue(greenish > MIN_TEXTURED_SHARE, "green share of the head: " + greenish);
        assertTrue(on(() -> window.status().textureText()).startsWith("green.png — 64 × 64"));
    }

    @Test
    @Order(6)
    void aBrokenMeshFileGivesAOneLineMessageNamingFileAndLine(@TempDir Path dir) throws Exception {
        Path bad = dir.resolve("broken.obj");
        Files.writeString(bad, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
        BackgroundLoad<?> load = on(() -> window.openMesh(bad));
        assertThrows(java.util.concurrent.ExecutionException.class, () -> load.get(PAINT_TIMEOUT_S, TimeUnit.SECONDS));
        waitUntil(() -> on(() -> window.status().messageText()).contains("line"));
        String msg = on(() -> window.status().messageText());
        assertTrue(msg.contains("broken.obj") && msg.contains("line 4"), msg);
        assertFalse(msg.contains("\n") || msg.contains("Exception"), msg);
        // The head stays.
        assertTrue(on(() -> window.status().meshText()).contains("3,260 vertices"));
    }

    @Test
    @Order(7)
    void exportedObjReopensWithItsTextureAndAScreenshotIsSaved(@TempDir Path dir) throws Exception {
        clickViewItem("Textured");
        Path obj = dir.resolve("exported.obj");
        on(() -> TexturedObjExport.write(window.view().mesh(), window.view().texture(), obj));
        on(() -> window.openMesh(obj)).get(PAINT_TIMEOUT_S, TimeUnit.SECONDS);
        waitUntil(() -> on(() -> window.textureName()).equals("exported.png"));
        assertEquals("exported.obj", on(() -> window.meshName()));
        assertTrue(on(() -> window.status().meshText()).contains("3,260 vertices"));

        Path png = dir.resolve("view.png");
        EventQueue.invokeAndWait(() -> new ExportDialog(window).screenshot(png));
        BufferedImage shot = ImageIO.read(png.toFile());
        assertEquals((int) on(() -> window.view().framebufferWidth()), shot.getWidth());
        assertEquals((int) on(() -> window.view().framebufferHeight()), shot.getHeight());
        double head = headShare(shot);
        assertTrue(head >= MIN_HEAD_SHARE && 1 - head >= MIN_BACKGROUND_SHARE, "head share in the exported screenshot: " + head);
    }

    @Test
    @Order(8)
    void darkThemeSwitchesTheLookAndFeelAndIsRemembered() throws Exception {
        String saved = Theme.prefs().get("theme", null);
        try {
            BufferedImage light = canvasPart(settleAndCaptureWindow(null));
            clickViewItem("Dark theme");
            assertTrue(javax.swing.UIManager.getLookAndFeel() instanceof com.formdev.flatlaf.FlatDarkLaf);
            assertEquals(Theme.DARK, Theme.remembered());
            BufferedImage dark = canvasPart(settleAndCaptureWindow("main-window-dark.png"));
            assertTrue(meanChange(light, dark) > MIN_MEAN_CHANGE, "the view background did not follow the theme");
            clickViewItem("Light theme");
            assertTrue(javax.swing.UIManager.getLookAndFeel() instanceof com.formdev.flatlaf.FlatLightLaf);
        } finally {
            if (saved == null) Theme.prefs().remove("theme");
            else Theme.prefs().put("theme", saved);
        }
    }

    @Test
    @Order(9)
    void realKeysAndMouseDriveTheCamera() throws Exception {
        Rectangle canvas = on(() -> new Rectangle(window.view().getLocationOnScreen(), window.view().getSize()));
        int cx = canvas.x + canvas.width / 2, cy = canvas.y + canvas.height / 2;
        // Focus the window by clicking the status bar, then press 2 (side view).
        Point status = on(() -> window.status().getLocationOnScreen());
        robot.mouseMove(status.x + 5, status.y + 5);
        robot.mousePress(java.awt.event.InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(java.awt.event.InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        robot.keyPress(java.awt.event.KeyEvent.VK_2);
        robot.keyRelease(java.awt.event.KeyEvent.VK_2);
        waitUntil(() -> Math.abs(yawDegrees() - Camera.Preset.LEFT_SIDE.yawDegrees()) < TOL_DEGREES);
        // Left-drag to the right turns the head: the yaw decreases.
        robot.mouseMove(cx, cy);
        robot.mousePress(java.awt.event.InputEvent.BUTTON1_DOWN_MASK);
        for (int i = 1; i <= 10; i++) {
            robot.mouseMove(cx + 10 * i, cy);
            robot.delay(10);
        }
        robot.mouseRelease(java.awt.event.InputEvent.BUTTON1_DOWN_MASK);
        waitUntil(() -> yawDegrees() < Camera.Preset.LEFT_SIDE.yawDegrees() - 1);
        // The wheel zooms: one notch away from the user moves the camera back.
        double d0 = on(() -> window.view().camera().distance());
        robot.mouseWheel(1);
        waitUntil(() -> on(() -> window.view().camera().distance()) > d0);
        // Double-click resets to the fitted front view.
        robot.mouseMove(cx, cy);
        robot.mousePress(java.awt.event.InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(java.awt.event.InputEvent.BUTTON1_DOWN_MASK);
        robot.mousePress(java.awt.event.InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(java.awt.event.InputEvent.BUTTON1_DOWN_MASK);
        waitUntil(() -> Math.abs(yawDegrees()) < TOL_DEGREES);
        // W switches to wireframe.
        robot.keyPress(java.awt.event.KeyEvent.VK_W);
        robot.keyRelease(java.awt.event.KeyEvent.VK_W);
        waitUntil(() -> on(() -> window.view().mode()) == ViewMode.WIREFRAME);
        clickViewItem("Textured");
    }

    @Test
    @Order(10)
    void droppingAPlyAndAnImageOpensBoth(@TempDir Path dir) throws Exception {
        Path ply = dir.resolve("head.ply");
        org.facefit.mesh.io.MeshIO.write(org.facefit.data.EmbeddedData.genericHead(), ply);
        Path red = dir.resolve("red.bmp");
        BufferedImage r = new BufferedImage(16, 8, BufferedImage.TYPE_INT_RGB);
        ImageIO.write(r, "bmp", red.toFile());
        java.awt.datatransfer.Transferable files = new java.awt.datatransfer.Transferable() {
            public java.awt.datatransfer.DataFlavor[] getTransferDataFlavors() {
                return new java.awt.datatransfer.DataFlavor[] {java.awt.datatransfer.DataFlavor.javaFileListFlavor};
            }
            public boolean isDataFlavorSupported(java.awt.datatransfer.DataFlavor f) {
                return java.awt.datatransfer.DataFlavor.javaFileListFlavor.equals(f);
            }
            public Object getTransferData(java.awt.datatransfer.DataFlavor f) {
                return List.of(ply.toFile(), red.toFile());
            }
        };
        assertTrue(on(() -> window.getTransferHandler().importData(new javax.swing.TransferHandler.TransferSupport(window.getRootPane(), files))));
        waitUntil(() -> on(() -> window.meshName()).equals("head.ply") && on(() -> window.textureName()).equals("red.bmp"));
        assertTrue(on(() -> window.status().meshText()).contains("3,260 vertices, 6,388 triangles"));
        assertTrue(on(() -> window.status().textureText()).contains("16 × 8"));
    }

    // --- helpers ---

    static <T> T on(Callable<T> c) throws Exception {
        return OnEdt.call(c);
    }

    static double yawDegrees() throws Exception {
        return Math.toDegrees(on(() -> window.view().camera().yaw()));
    }

    static void waitUntil(Callable<Boolean> condition) throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(PAINT_TIMEOUT_S);
        while (!condition.call()) {
            if (System.nanoTime() > end) fail("timed out waiting");
            Thread.sleep(10);
        }
    }

    static void clickViewItem(String text) throws Exception {
        int before = window.view().diagnostics().paintCount();
        EventQueue.invokeAndWait(() -> window.viewMenu().item(text).doClick(0));
        waitForPaintAfter(before);
    }

    static void waitForPaintAfter(int count) throws InterruptedException {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(PAINT_TIMEOUT_S);
        while (window.view().diagnostics().paintCount() <= count) {
            if (System.nanoTime() > end) fail("the view did not repaint");
            Thread.sleep(10);
        }
    }

    /** Forces a fresh frame, waits for it, and reads the window from the screen. */
    static BufferedImage settleAndCaptureWindow(String name) throws Exception {
        int before = window.view().diagnostics().paintCount();
        EventQueue.invokeAndWait(() -> window.view().repaint());
        waitForPaintAfter(before);
        robot.waitForIdle();
        robot.delay(150);
        Rectangle r = on(window::getBounds);
        BufferedImage img = robot.createScreenCapture(r);
        if (name != null) ImageIO.write(img, "png", SHOTS.resolve(name).toFile());
        return img;
    }

    /** The canvas's rectangle cut out of a window screenshot (logical pixels). */
    static BufferedImage canvasPart(BufferedImage windowShot) throws Exception {
        Rectangle c = on(() -> {
            Point p = window.view().getLocationOnScreen();
            Point w = window.getLocationOnScreen();
            return new Rectangle(p.x - w.x, p.y - w.y, window.view().getWidth(), window.view().getHeight());
        });
        return windowShot.getSubimage(c.x, c.y, c.width, c.height);
    }

    static boolean differs(int rgb, int bg) {
        int d = Math.abs(((rgb >> 16) & 255) - ((bg >> 16) & 255)) + Math.abs(((rgb >> 8) & 255) - ((bg >> 8) & 255))
                + Math.abs((rgb & 255) - (bg & 255));
        return d > TOL_BACKGROUND;
    }

    /** A test of a pixel against its row's background. */
    interface PixelTest {
        boolean test(int rgb, int rowBackground);
    }

    static double headShare(BufferedImage img) {
        return share(img, MainWindowTest::differs);
    }

    static int chroma(int rgb) {
        int r = (rgb >> 16) & 255, g = (rgb >> 8) & 255, b = rgb & 255;
        return Math.max(r, Math.max(g, b)) - Math.min(r, Math.min(g, b));
    }

    static double share(BufferedImage img, PixelTest test) {
        long n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            int bg = img.getRGB(0, y);
            for (int x = 0; x < img.getWidth(); x++) if (test.test(img.getRGB(x, y), bg)) n++;
        }
        return n / (double) (img.getWidth() * img.getHeight());
    }

    static double meanChange(BufferedImage a, BufferedImage b) {
        assertEquals(a.getWidth(), b.getWidth());
        assertEquals(a.getHeight(), b.getHeight());
        long sum = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                int p = a.getRGB(x, y), q = b.getRGB(x, y);
                sum += Math.abs(((p >> 16) & 255) - ((q >> 16) & 255)) + Math.abs(((p >> 8) & 255) - ((q >> 8) & 255)) + Math.abs((p & 255) - (q & 255));
            }
        }
        return sum / (double) (a.getWidth() * a.getHeight());
    }
}
