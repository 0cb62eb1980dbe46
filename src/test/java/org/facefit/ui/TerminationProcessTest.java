package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.*;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.facefit.data.EmbeddedData;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.facefit.settings.Settings;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code kill -TERM} on a real FaceFit process: the application (the jar's main class on the build's
 * class path, on the test's display) opens a photo, which modifies the project; once the window's title
 * says "(unsaved)" (read from the X server with {@code xwininfo}), the process gets SIGTERM. It must end
 * within {@link #STOP_BOUND_S} with the unsaved project in its recovery copy — a valid project naming the
 * photo — although the autosave interval is an hour: the copy comes from the shutdown hook.
 */
@Tag("window")
class TerminationProcessTest {
    /** The application's start on a loaded machine (the window, the GL context, the photo read). */
    static final long START_S = 120;
    /** From SIGTERM to the process gone: the hook waits at most 2 s for the window; the rest is the JVM's teardown. */
    static final long STOP_BOUND_S = 8;
    /** The exit status of a JVM that ended on SIGTERM (128 + 15). */
    static final int SIGTERM_STATUS = 143;

    @Test
    void sigtermEndsTheAppWithTheUnsavedProjectInItsRecoveryCopy(@TempDir Path dir) throws Exception {
        Path photo = dir.resolve("photo.png");
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            Files.copy(in, photo);
        }
        Path recovery = dir.resolve("recovery");
        Path err = dir.resolve("stderr.txt");
        String java = ProcessHandle.current().info().command().orElse("java");
        String cp = System.getProperty("surefire.test.class.path", System.getProperty("java.class.path"));
        List<String> cmd = new ArrayList<>(List.of(java, "-Xmx1g", "-cp", cp,
                "-D" + Settings.TIMING + "=true", "-D" + Settings.RECOVERY_DIR + "=" + recovery,
                "-D" + Settings.CACHE_DIR + "=" + dir.resolve("cache"), "-D" + Settings.AUTOSAVE_SECONDS + "=3600",
                "-Djava.util.prefs.userRoot=" + dir.resolve("prefs"), "-D" + Settings.THEME + "=light",
                "org.facefit.launch.Launcher", "gui", photo.toString()));
        Process app = new ProcessBuilder(cmd).redirectErrorStream(false).redirectError(err.toFile())
                .redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        try {
            awaitUnsavedTitle(app, err);
            assertEquals(List.of(), copies(recovery), "no periodic copy yet: the one after the signal is the hook's");
            long t0 = System.nanoTime();
            app.destroy(); // SIGTERM
            boolean ended = app.waitFor(STOP_BOUND_S, TimeUnit.SECONDS);
            long ms = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - t0);
            String log = Files.readString(err, StandardCharsets.UTF_8);
            assertTrue(ended, "still running " + STOP_BOUND_S + " s after SIGTERM; its stderr:\n" + log);
            assertEquals(SIGTERM_STATUS, app.exitValue(), "ended by the signal, in " + ms + " ms:\n" + log);
            assertFalse(log.contains("did not close within"), log);
            List<Path> copies = copies(recovery);
            assertEquals(1, copies.size(), "one recovery copy in " + recovery + ":\n" + log);
            assertTrue(log.contains(copies.get(0).toString()), "the copy is named on stderr:\n" + log);
            Project p = ProjectIO.read(copies.get(0));
            assertNotNull(p.textureSource(), "the copy's texture");
            assertTrue(p.textureSource().endsWith("photo.png"), "the opened photo is the copy's texture: " + p.textureSource());
            Path manifest = copies.get(0).resolveSibling(copies.get(0).getFileName().toString().replace(".facefit.json", ".manifest.json"));
            assertTrue(Files.isRegularFile(manifest), "the copy's manifest");
        } finally {
            app.destroyForcibly();
        }
    }

    private static List<Path> copies(Path recovery) throws IOException {
        if (!Files.isDirectory(recovery)) return List.of();
        try (Stream<Path> s = Files.list(recovery)) {
            return s.filter(p -> p.getFileName().toString().endsWith(".facefit.json")).toList();
        }
    }

    /**
     * Polls the X server's window list until FaceFit's title says "(unsaved)" and the application's start-up
     * timing on stderr says the renderer is initialised: the signal then comes to a started window, not to an event
     * thread still creating its OpenGL context (which on a busy machine can outlast the hook's wait).
     */
    private static void awaitUnsavedTitle(Process app, Path err) throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(START_S);
        while (!windowTitles().contains("(unsaved)") || !Files.readString(err, StandardCharsets.UTF_8).contains("renderer initialised")) {
            assertTrue(app.isAlive(), "the application ended: " + Files.readString(err, StandardCharsets.UTF_8));
            assertTrue(System.nanoTime() < end, "no unsaved FaceFit window within " + START_S + " s; titles:\n" + windowTitles());
            Thread.sleep(200); // polling another process's window: nothing to wait on in this JVM
        }
    }

    private static String windowTitles() throws IOException, InterruptedException {
        Process p;
        try {
            p = new ProcessBuilder("xwininfo", "-root", "-tree").redirectErrorStream(true).start();
        } catch (IOException e) {
            throw new IOException("xwininfo (x11-utils, installed by ./test) is needed to read the window titles", e);
        }
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        p.waitFor();
        return out;
    }
}
