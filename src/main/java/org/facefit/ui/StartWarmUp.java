package org.facefit.ui;

import java.awt.Font;
import java.awt.font.FontRenderContext;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.facefit.ui.view.StartupTiming;

/**
 * Work the window's first frame needs that does not depend on the window, started on two background
 * threads before the event thread builds anything, so that the machine's two cores share it with the
 * look-and-feel set-up and the window's construction instead of the event thread doing it in turn:
 * <ul>
 *   <li>OpenGL: LWJGL's native library and OpenGL bindings, the driver's shared library (Mesa's
 *       {@code swrast_dri.so} and with it LLVM, when it is where Debian and Ubuntu put it), the canvas and
 *       renderer classes and the matrix library's start-up;</li>
 *   <li>Swing: the font system (fontconfig, FreeType), which the look and feel asks for first, and the
 *       JSON library the window's recovery store initialises.</li>
 * </ul>
 * Each step only loads or initialises what the window would load or initialise a moment later on its
 * own; none creates a window or a context, and a failure is ignored (the window reports its own).
 */
final class StartWarmUp {
    /** Mesa's driver library, where the distributions install it (one file behind every Gallium driver). */
    static final List<String> DRIVER_FILES = List.of("/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so",
            "/usr/lib64/dri/swrast_dri.so", "/usr/lib/dri/swrast_dri.so");

    private StartWarmUp() {
    }

    /** Starts both threads (daemons: they never keep the JVM alive). */
    static void begin() {
        start("facefit-warm-up-gl", StartWarmUp::openGl);
        start("facefit-warm-up-ui", StartWarmUp::swing);
    }

    private static void start(String name, Runnable work) {
        Thread t = new Thread(work, name);
        t.setDaemon(true);
        t.start();
    }

    private static void openGl() {
        ClassLoader cl = StartWarmUp.class.getClassLoader();
        try {
            Class.forName("org.lwjgl.opengl.GL", true, cl);
            StartupTiming.mark("OpenGL library loaded");
            for (String f : DRIVER_FILES) {
                if (Files.isRegularFile(Path.of(f))) {
                    System.load(f);
                    StartupTiming.mark("OpenGL driver loaded");
                    break;
                }
            }
            Class.forName("org.lwjgl.opengl.awt.AWTGLCanvas", false, cl);
            Class.forName("org.lwjgl.opengl.awt.PlatformLinuxGLCanvas", false, cl);
            Class.forName("org.facefit.render.SceneRenderer", true, cl);
            new org.joml.Matrix4f().setPerspective(1f, 1f, 0.1f, 10f);
        } catch (ClassNotFoundException | LinkageError | SecurityException e) {
            // The canvas reports a missing OpenGL when it paints; nothing to do here.
        }
    }

    private static void swing() {
        try {
            new Font(Font.SANS_SERIF, Font.PLAIN, 13).getStringBounds("FaceFit", new FontRenderContext(null, true, true));
            Class.forName("org.facefit.ui.doc.RecoveryStore", true, StartWarmUp.class.getClassLoader());
        } catch (ClassNotFoundException | LinkageError | RuntimeException e) {
            // Only an earlier start of what the window does anyway.
        }
        StartupTiming.mark("warm-up done");
    }
}
