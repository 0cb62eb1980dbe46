package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.*;

import de.javagl.jgltf.model.AccessorFloatData;
import de.javagl.jgltf.model.AccessorIntData;
import de.javagl.jgltf.model.GltfModel;
import de.javagl.jgltf.model.MeshPrimitiveModel;
import de.javagl.jgltf.model.io.GltfModelReader;
import de.javagl.jgltf.model.v2.MaterialModelV2;
import java.awt.Robot;
import java.awt.Window;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import java.util.function.Supplier;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.ui.compare.CompareWindow;
import org.facefit.ui.teach.TeachDialog;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The main window's conventions under Xvfb, with real key events (the Robot): Escape closes every
 * tool window the window opens (stepper, compare, help, preferences, messages), the glTF export of the
 * mapped head is read back by an independent glTF reader (JglTF) and checked against what the view
 * draws (the head and the caps behind its openings: vertices, UVs, the embedded texture), Open… tells a project, a mesh and a photo apart by
 * their content when the extension says nothing.
 */
@Tag("window")
class ConventionsWindowTest {
    static final long TIMEOUT_S = 60;
    /** How long a tool window may take to get the keyboard focus after it opened. */
    static final long FOCUS_S = 10;
    static final double TOL_FLOAT32 = 1e-5;
    static final double TOL_UV = 1e-6;

    static MainWindow window;
    static Robot robot;

    @BeforeAll
    static void open() throws Exception {
        robot = new Robot();
        window = MainWindowFixture.openMapped(TIMEOUT_S, robot);
    }

    @AfterAll
    static void close() throws Exception {
        MainWindowFixture.close(window);
    }

    @Test
    void escapeClosesEveryToolWindow() throws Exception {
        List<Supplier<Window>> openers = List.of(
                () -> TeachDialog.open(window, Project.defaultProject()),
                () -> CompareWindow.open(window, Project.defaultProject(), null),
                () -> ControlsDialog.show(window),
                () -> PreferencesDialog.show(window),
                () -> {
                    window.showMessages();
                    return window.messages();
                });
        for (Supplier<Window> opener : openers) {
            Window w = on(opener::get);
            String name = on(() -> w.getClass().getSimpleName());
            awaitFocus(w, name);
            key(KeyEvent.VK_ESCAPE);
            long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(FOCUS_S);
            while (on(w::isShowing)) {
                assertTrue(System.nanoTime() < end, "Escape did not close " + name);
                robot.waitForIdle();
            }
        }
    }

    @Test
    void glbExportIsReadBackByAnIndependentReader(@TempDir Path dir) throws Exception {
        Path glb = dir.resolve("head.glb");
        assertTrue(on(() -> window.view().hasCaps()), "the mapped head is drawn with caps behind its openings");
        Mesh shown = on(() -> window.view().drawnMesh());
        int headTriangles = on(() -> window.view().mesh().triangleCount());
        assertTrue(shown.triangleCount() > headTriangles, "the caps' triangles are drawn and exported: " + shown.triangleCount()
                + " triangles, the head alone " + headTriangles);
        BufferedImage texture = on(() -> window.view().texture());
        on(() -> new ExportDialog(window).export(glb, HeadExport.Format.GLB)).get(TIMEOUT_S, TimeUnit.SECONDS);
        robot.waitForIdle();
        assertTrue(on(() -> window.status().messageText()).contains("head.glb"), on(() -> window.status().messageText()));
        GltfModel model = new GltfModelReader().read(glb);
        MeshPrimitiveModel prim = model.getMeshModels().get(0).getMeshPrimitiveModels().get(0);
        AccessorFloatData p = (AccessorFloatData) prim.getAttributes().get("POSITION").getAccessorData();
        AccessorFloatData t = (AccessorFloatData) prim.getAttributes().get("TEXCOORD_0").getAccessorData();
        AccessorIntData idx = (AccessorIntData) prim.getIndices().getAccessorData();
        assertEquals(3 * shown.triangleCount(), prim.getIndices().getCount(), "every triangle");
        Set<Long> pairs = new HashSet<>();
        for (int c = 0; c < 3 * shown.triangleCount(); c++) pairs.add((long) shown.triangles()[c] << 32 | shown.triangleTexCoords()[c]);
        assertEquals(pairs.size(), p.getNumElements(), "one glTF vertex per (vertex, UV) pair of the shown head");
        for (int c = 0; c < 3 * shown.triangleCount(); c++) {
            int g = idx.get(c), v = shown.triangles()[c], tc = shown.triangleTexCoords()[c];
            assertEquals(shown.x(v), p.get(g, 0), TOL_FLOAT32);
            assertEquals(shown.y(v), p.get(g, 1), TOL_FLOAT32);
            assertEquals(shown.z(v), p.get(g, 2), TOL_FLOAT32);
            assertEquals(shown.texCoords()[2 * tc], t.get(g, 0), TOL_UV, "u at corner " + c);
            assertEquals(1 - shown.texCoords()[2 * tc + 1], t.get(g, 1), TOL_UV, "v at corner " + c);
        }
        ByteBuffer png = ((MaterialModelV2) prim.getMaterialModel()).getBaseColorTexture().getImageModel().getImageData();
        byte[] bytes = new byte[png.remaining()];
        png.get(bytes);
        assertArrayEquals(Rgba.toArgb(ImageFiles.fromBufferedImage(texture)),
                Rgba.toArgb(ImageFiles.read(new ByteArrayInputStream(bytes), "embedded texture")),
                "the texture the view shows is embedded");
    }

    @Test
    void filesAreToldApartByContent(@TempDir Path dir) throws Exception {
        Path project = dir.resolve("a-project");
        Files.writeString(project, "{ \"version\": 1, \"correspondences\": [] }");
        Path photo = dir.resolve("a-photo");
        ImageFiles.writePng(Rgba.create(4, 4), photo);
        Path mesh = dir.resolve("a-mesh");
        Files.writeString(mesh, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
        Path other = dir.resolve("notes");
        Files.writeString(other, "nothing FaceFit opens");
        assertEquals(FileKinds.Kind.PROJECT, FileKinds.kind(project));
        assertEquals(FileKinds.Kind.IMAGE, FileKinds.kind(photo));
        assertEquals(FileKinds.Kind.MESH, FileKinds.kind(mesh));
        assertEquals(FileKinds.Kind.UNKNOWN, FileKinds.kind(other));
        assertEquals(FileKinds.Kind.MESH, FileKinds.kind(Path.of("head.glb")), "by extension first");
    }

    private static void awaitFocus(Window w, String name) throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(FOCUS_S);
        while (!on(() -> w.isFocused() && w.getFocusOwner() != null)) {
            assertTrue(System.nanoTime() < end, name + " never got the keyboard focus when it opened");
            robot.waitForIdle();
            robot.delay(20);
        }
    }

    private static void key(int code) {
        robot.keyPress(code);
        robot.keyRelease(code);
        robot.waitForIdle();
    }

    static <T> T on(Callable<T> c) throws Exception {
        return OnEdt.call(c);
    }
}
