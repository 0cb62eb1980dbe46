package org.facefit.ui;

import java.awt.EventQueue;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.InputStream;
import java.lang.management.ManagementFactory;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.facefit.settings.Settings;
import org.facefit.ui.doc.Dialogs;
import java.awt.GraphicsEnvironment;
import java.awt.Image;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.io.UncheckedIOException;
import javax.swing.Timer;
import org.facefit.ui.view.StartupTiming;

/**
 * Starts the desktop application. {@code org.facefit.launch.Launcher} calls {@link #launch(List)} when
 * {@code ./facefit} has no arguments or is {@code ./facefit gui FILE...}.
 *
 * <p>The embedded head and photo are read on a background thread while the event thread builds the
 * window, so the window and the head appear as early as possible. System properties:
 * <ul>
 *   <li>{@code facefit.screenshot=PATH}: once the head is drawn, save a screenshot of the whole
 *       window to PATH (PNG) and exit — how docs/images/main-window.png is made;</li>
 *   <li>{@code facefit.theme=light|dark}: overrides the remembered theme for this run;</li>
 *   <li>{@code facefit.timing=true}: print when the window and the head appeared, in ms since the
 *       JVM started.</li>
 * </ul>
 */
public final class FaceFitApp {
    /** The longest the default mapping waits for the first head frame after the head was read, ms. */
    static final int MAPPING_HOLD_MS = 3000;

    private FaceFitApp() {
    }

    /**
     * The head and photo FaceFit opens with, and the default project's mapping: the last run's
     * ({@link StartMapCache}) when its inputs and the code are the same, else the one bundled in the jar
     * ({@link StartMapCache#bundled}). With one, the head already carries the mapped UVs and {@code mapped}
     * is the rendering texture; without ({@code mapped} null) the head keeps its own UVs, which were never
     * mapped to the photo, and is drawn untextured until the editor's mapping is ready.
     */
    record Defaults(Mesh head, BufferedImage photo, BufferedImage mapped, boolean cacheHit) {
        static Defaults load() {
            try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
                // The project's own PNG decoder: exact, and no ImageIO start-up on the way to the first frame.
                BufferedImage photo = ImageFiles.toBufferedImage(ImageFiles.read(in, "embedded photo"));
                Mesh head = EmbeddedData.genericHead();
                StartMapCache.Entry cached = StartMapCache.read(head.vertexCount()).orElse(null);
                StartMapCache.Entry shown = cached != null ? cached : StartMapCache.bundled(head.vertexCount()).orElse(null);
                if (shown != null && (shown.texture().getWidth() != photo.getWidth() || shown.texture().getHeight() != photo.getHeight())) {
                    shown = null;
                }
                if (shown != null) head.setTexCoords(shown.uv(), head.triangles().clone());
                return new Defaults(head, photo, shown == null ? null : shown.texture(), cached != null);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
    }

    /** Opens the main window and blocks until it is closed (then the caller exits the JVM: no thread keeps it waiting). */
    public static void launch(List<String> files) throws InterruptedException, InvocationTargetException {
        if (GraphicsEnvironment.isHeadless()) {
            throw new IllegalStateException("no display to open a window on (is DISPLAY set?); "
                    + "the headless commands are listed by ./facefit --help");
        }
        Dialogs.use(Dialogs.swing());
        if (Settings.timing()) Runtime.getRuntime().addShutdownHook(new Thread(() -> timing("JVM exit"), "facefit-timing"));
        MainWindow w;
        try {
            w = open(files.stream().map(Path::of).toList());
        } catch (InvocationTargetException e) {
            Throwable c = e.getCause() != null ? e.getCause() : e;
            throw new IllegalStateException(c.getMessage() != null ? c.getMessage() : c.toString(), c);
        }
        CountDownLatch closed = new CountDownLatch(1);
        EventQueue.invokeAndWait(() -> w.addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosed(WindowEvent e) {
                closed.countDown();
            }
        }));
        Termination.install(w, closed);
        closed.await();
        timing("window closed");
    }

    /**
     * Ends the process after an orderly quit, once the window's own closing work (autosave, recovery
     * copy) has run and the preferences are written: {@link Runtime#halt} skips the JVM's exit wait (AWT's
     * native thread, pools) of several hundred milliseconds. Shutdown hooks do not run, so everything they
     * would do is done here first (after a stop signal the hooks run instead and this returns); a class-data
     * archive being recorded is still written by the JVM.
     */
    public static void haltAfterQuit(int code) {
        if (shuttingDown()) return; // a stop signal: the shutdown hooks (Termination) finish the work
        try {
            EventQueue.invokeAndWait(() -> { }); // every windowClosed listener has returned
            timing("event queue passed");
            java.util.prefs.Preferences.userRoot().flush();
            timing("preferences written");
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (InvocationTargetException | java.util.prefs.BackingStoreException e) {
            System.err.println("facefit: could not write the preferences: " + e.getMessage());
        }
        timing("JVM exit");
        System.out.flush();
        System.err.flush();
        Runtime.getRuntime().halt(code);
    }

    /**
     * Opens the main window without waiting for it to close: on the given files, or on the embedded
     * head and photo when there are none. Returns once the window is visible. Its questions go to
     * the {@link Dialogs} service in use (tests install {@link Dialogs#headless()} first).
     */
    public static MainWindow open(List<Path> files) throws InterruptedException, InvocationTargetException {
        return open(files, Defaults::load);
    }

    /** {@link #open(List)} with the defaults {@code load} reads when there are no files (tests: a start without a mapping). */
    static MainWindow open(List<Path> files, java.util.function.Supplier<Defaults> load)
            throws InterruptedException, InvocationTargetException {
        StartWarmUp.begin();
        timing("launch");
        CompletableFuture<Defaults> defaults = files.isEmpty()
                ? CompletableFuture.supplyAsync(load)
                : CompletableFuture.completedFuture(null);
        MainWindow[] holder = new MainWindow[1];
        // The default project's mapping is built after the first frame with the head (or, should no frame come,
        // a few seconds after the head was read): on two cores it would otherwise slow that frame.
        CompletableFuture<Void> headDrawn = new CompletableFuture<>();
        EventQueue.invokeAndWait(() -> {
            Theme theme = themeForThisRun();
            theme.install();
            timing("look and feel installed");
            MainWindow w = new MainWindow(theme);
            timing("window built");
            holder[0] = w;
            w.view().onFirstPaint(() -> {
                headDrawn.complete(null);
                whenHeadDrawn(w);
            });
            if (files.isEmpty()) w.editTools().holdSessionsUntil(headDrawn);
            // Plain frames until the default project's mapping is ready (StartMapWriter ends them).
            w.view().setStartFrames(files.isEmpty());
            w.setVisible(true);
            timing("window visible");
            if (!files.isEmpty()) w.open(files);
        });
        MainWindow w = holder[0];
        defaults.whenComplete((d, err) -> EventQueue.invokeLater(() -> {
            if (err != null) {
                w.view().setStartFrames(false);
                w.showError("Could not open the default head", String.valueOf(err.getCause() != null ? err.getCause().getMessage() : err));
            } else if (d != null) {
                timing("default head and photo read");
                if (!d.cacheHit()) timing("start-up mapping cache missed" + (d.mapped() != null ? "; the bundled mapping shown" : ""));
                w.showTexture(d.photo(), "astronaut_eileen_collins_nasa_pd.png");
                w.showMesh(d.head(), "generic head (MakeHuman hm08)");
                // Never the photo on UVs not mapped to it: the mapped texture, or none (shaded) until the mapping is ready.
                w.headView().headTexture(d.mapped());
                String from = d.cacheHit() ? "the mapping of the last run" : "its bundled mapping";
                w.status().message(d.mapped() != null ? "Default project (" + from + "; the editor is being prepared)"
                        : "Default head and photo (the head is untextured until the mapping is ready)");
                StartMapWriter.whenMapped(w, d.photo(), !d.cacheHit(), d.mapped() == null);
                Timer fallback = new Timer(MAPPING_HOLD_MS, e -> headDrawn.complete(null));
                fallback.setRepeats(false);
                fallback.start();
            }
            // After the defaults are shown, so a restored project's mesh and texture stay on top.
            w.documentFiles().offerRecovery();
        }));
        return w;
    }

    private static boolean shuttingDown() {
        Thread probe = new Thread(() -> { });
        try {
            Runtime.getRuntime().addShutdownHook(probe);
            Runtime.getRuntime().removeShutdownHook(probe);
            return false;
        } catch (IllegalStateException e) {
            return true;
        }
    }

    private static Theme themeForThisRun() {
        String t = Settings.theme().orElse("");
        if (t.equals("dark")) return Theme.DARK;
        if (t.equals("light")) return Theme.LIGHT;
        return Theme.remembered();
    }

    private static void whenHeadDrawn(MainWindow w) {
        timing("head drawn");
        String shot = Settings.screenshot().orElse(null);
        if (shot == null) return;
        Thread t = new Thread(() -> {
            try {
                Thread.sleep(500); // let the menus and status bar settle
                Rectangle[] r = new Rectangle[1];
                EventQueue.invokeAndWait(() -> r[0] = w.getBounds());
                // Device pixels on a HiDPI screen: the largest variant of the capture.
                List<Image> variants = new Robot().createMultiResolutionScreenCapture(r[0]).getResolutionVariants();
                Image best = variants.get(variants.size() - 1);
                BufferedImage img = new BufferedImage(best.getWidth(null), best.getHeight(null), BufferedImage.TYPE_INT_RGB);
                img.getGraphics().drawImage(best, 0, 0, null);
                Path p = Path.of(shot);
                if (p.toAbsolutePath().getParent() != null) Files.createDirectories(p.toAbsolutePath().getParent());
                ImageFiles.writePng(ImageFiles.fromBufferedImage(img), p);
                System.err.println("facefit: screenshot saved to " + p);
                System.exit(0);
            } catch (Exception e) {
                System.err.println("facefit: screenshot failed: " + e);
                System.exit(1);
            }
        }, "facefit-screenshot");
        t.setDaemon(true);
        t.start();
    }

    static void timing(String what) {
        StartupTiming.mark(what);
    }
}
