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
 * the project keeps its mesh, and a mesh without triangles gets no offer to re-attach points to it.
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
