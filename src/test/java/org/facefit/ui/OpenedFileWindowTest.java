package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.EventQueue;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import javax.swing.JList;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.io.MeshIO;
import org.facefit.project.Project;
import org.facefit.ui.doc.Dialogs;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;

/**
 * Files opened in the real window (Xvfb): an OBJ read with warnings lists every one of them (file and
 * line) in the messages window the status bar's "N warnings…" opens, Escape closes it; a .glb with an
 * embedded texture becomes the project's mesh and texture, and the texture shown is the embedded one,
 * pixel for pixel. Screenshots in target/screenshots/.
 */
@Tag("window")
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class OpenedFileWindowTest {
    static final long TIMEOUT_S = 60;
    /** Size of the embedded texture: small, and unlike the portrait's. */
    static final int TEX_W = 64, TEX_H = 32;
    static final Path SHOTS = MainWindowFixture.SHOTS;

    @TempDir
    static Path dir;
    static MainWindow w;

    @BeforeAll
    static void open() throws Exception {
        Dialogs.use(Dialogs.headless());
        // outside the temporary folder: the closing window's last autosave may still be writing when it is deleted
        System.setProperty("facefit.recoveryDir", Files.createTempDirectory("facefit-recovery").toString());
        Files.createDirectories(SHOTS);
        w = FaceFitApp.open(List.of());
        SourceChangesWindowTest.waitUntil(() -> SourceChangesWindowTest.on(
                () -> !w.document().project().correspondences().isEmpty() && w.photo() != null), "the default project");
    }

    @AfterAll
    static void close() throws Exception {
        if (w != null) EventQueue.invokeAndWait(w::dispose);
    }

    static <T> T edt(Callable<T> c) throws Exception { return DocumentWindowTest.edt(c); }

    @Test
    @Order(1)
    void warningsOfAnObjAreListedInTheMessagesWindow() throws Exception {
        // the generic head as OBJ (same topology: no question), a missing MTL, and normal indices without any 'vn'
        Path obj = dir.resolve("dangling.obj");
        MeshIO.write(EmbeddedData.genericHead(), obj);
        StringBuilder sb = new StringBuilder("mtllib missing.mtl\n");
        for (String line : Files.readAllLines(obj, StandardCharsets.UTF_8)) {
            if (!line.startsWith("f ")) {
                if (!line.startsWith("mtllib")) sb.append(line).append('\n');
                continue;
            }
            String[] c = line.split(" ");
            sb.append('f');
            for (int i = 1; i < c.length; i++) sb.append(' ').append(c[i].contains("/") ? c[i] + "/1" : c[i] + "//1");
            sb.append('\n');
        }
        Files.writeString(obj, sb.toString(), StandardCharsets.UTF_8);
        List<String> expected = MeshIO.readWithWarnings(obj).warnings();
        assertTrue(expected.size() >= 2, "the file has warnings: " + expected);
        assertTrue(expected.stream().anyMatch(s -> s.contains("normal") && s.contains(", line ")), expected.toString());

        edt(() -> w.openMesh(obj)).get(TIMEOUT_S, TimeUnit.SECONDS);
        SourceChangesWindowTest.waitUntil(() -> SourceChangesWindowTest.on(() -> w.meshName().equals("dangling.obj")), "the OBJ shown");
        edt(() -> {
            assertTrue(w.status().detailsButton().isVisible(), "the status bar offers the warnings");
            assertEquals(expected.size() + " warnings…", w.status().detailsButton().getText());
            assertTrue(w.status().messageText().contains(expected.get(0)), w.status().messageText());
            w.status().detailsButton().doClick();
            return null;
        });
        SourceChangesWindowTest.waitUntil(() -> SourceChangesWindowTest.on(() -> w.messages().isShowing()), "the messages window");
        edt(() -> {
            MessagesWindow m = w.messages();
            assertFalse(m.isModal(), "the messages window does not block the main window");
            assertEquals(expected, m.lines(), "every warning listed");
            assertEquals(String.join("\n", expected), m.copyText(), "Copy takes every line");
            assertTrue(m.lines().stream().allMatch(s -> s.contains("dangling.obj")), "each line names the file");
            return null;
        });
        Robot robot = new Robot();
        robot.waitForIdle();
        robot.delay(300);
        shot(robot, edt(() -> w.messages().getBounds()), "messages-window.png");
        shot(robot, edt(() -> w.getBounds()), "messages-main-window.png");
        // Escape as a key event on the list (Swing's key bindings; without a window manager the focus may stay elsewhere)
        edt(() -> {
            JList<?> list = (JList<?>) MainWindowFixture.find(w.messages(), "messages.list");
            list.dispatchEvent(new KeyEvent(list, KeyEvent.KEY_PRESSED, System.currentTimeMillis(), 0, KeyEvent.VK_ESCAPE,
                    KeyEvent.CHAR_UNDEFINED));
            return null;
        });
        SourceChangesWindowTest.waitUntil(() -> SourceChangesWindowTest.on(() -> !w.messages().isShowing()), "Escape closes it");
        // View → Messages… opens it again with the same list
        edt(() -> { w.viewMenu().item("Messages…").doClick(); return null; });
        SourceChangesWindowTest.waitUntil(() -> SourceChangesWindowTest.on(() -> w.messages().isShowing()), "View → Messages…");
        edt(() -> { assertEquals(expected, w.messages().lines()); w.messages().setVisible(false); return null; });
    }

    @Test
    @Order(2)
    void aGlbWithAnEmbeddedTextureShowsIt() throws Exception {
        BufferedImage tex = new BufferedImage(TEX_W, TEX_H, BufferedImage.TYPE_INT_ARGB);
        for (int y = 0; y < TEX_H; y++) {
            for (int x = 0; x < TEX_W; x++) tex.setRGB(x, y, 0xff000000 | (x * 4) << 16 | (y * 8) << 8 | ((x + y) % 2) * 255);
        }
        Path glb = dir.resolve("textured.glb");
        MeshIO.writeGlb(EmbeddedData.genericHead(), ImageFiles.fromBufferedImage(tex), glb);

        edt(() -> w.openMesh(glb)).get(TIMEOUT_S, TimeUnit.SECONDS);
        SourceChangesWindowTest.waitUntil(() -> SourceChangesWindowTest.on(() -> w.textureName().equals("textured.glb")),
                "the texture shown");
        edt(() -> {
            BufferedImage shown = w.photo();
            assertEquals(TEX_W, shown.getWidth());
            assertEquals(TEX_H, shown.getHeight());
            for (int y = 0; y < TEX_H; y++) {
                for (int x = 0; x < TEX_W; x++) assertEquals(tex.getRGB(x, y), shown.getRGB(x, y), "pixel " + x + "," + y);
            }
            Project p = w.document().project();
            assertEquals(glb.toAbsolutePath().normalize(), p.resolve(p.meshSource()), "the project's mesh is the .glb");
            assertEquals(glb.toAbsolutePath().normalize(), p.resolve(p.textureSource()), "its texture is the one in the .glb");
            assertTrue(w.status().messageText().contains("embedded in textured.glb"), w.status().messageText());
            assertTrue(w.status().textureText().startsWith("textured.glb — 64 × 32"), w.status().textureText());
            return null;
        });
        // a project naming the .glb as its texture reads it back (File → Open project… shows it)
        edt(() -> w.loadTexture(glb)).get(TIMEOUT_S, TimeUnit.SECONDS);
        edt(() -> { assertEquals(TEX_W, w.photo().getWidth()); return null; });
        SourceChangesWindowTest.session(w);
        SourceChangesWindowTest.waitUntil(() -> SourceChangesWindowTest.on(() -> w.view().texture() != null), "the view's texture");
        ImageIO.write(edt(() -> w.view().texture()), "png", SHOTS.resolve("glb-view-texture.png").toFile());
        Robot robot = new Robot();
        robot.waitForIdle();
        robot.delay(500);
        shot(robot, edt(() -> w.getBounds()), "glb-embedded-texture.png");
        // Undo (the texture step): the portrait again
        edt(() -> { w.document().undo(); return null; });
        edt(() -> { assertFalse(w.textureName().equals("textured.glb"), w.textureName()); return null; });
    }

    static void shot(Robot robot, Rectangle r, String name) throws Exception {
        ImageIO.write(robot.createScreenCapture(r), "png", SHOTS.resolve(name).toFile());
    }
}
