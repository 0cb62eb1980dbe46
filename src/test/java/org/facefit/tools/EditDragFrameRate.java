package org.facefit.tools;

import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import org.facefit.curve.ParabolicCurve3D;
import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.facefit.template.FeatureTemplate;
import org.facefit.ui.FaceFitApp;
import org.facefit.ui.MainWindow;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.edit.EditController;
import org.facefit.ui.edit.EditMode;
import org.facefit.ui.edit.SessionEditModel;
import org.facefit.ui.OnEdt;
import org.joml.Vector3d;
import org.joml.Vector3f;

/**
 * Measures the frame rate of a template drag in the real window (run under Xvfb, not a test: numbers
 * go to docs/benchmarks/ui-edit.md). Argument: Loop subdivision levels of the embedded head (0 → 3,260
 * vertices, 2 → ≈52k). A Robot drags the mouth's middle1 curve up and down; reported: frames drawn per
 * second of drag, and per stage: event handling (state + listeners, without the drag step), drag step
 * (session: deform, re-flatten, remap), render (upload + draw + swap), and draw alone (repaints with
 * nothing changed, i.e. without uploads).
 *
 * <pre>xvfb-run -a -s "-screen 0 1600x1000x24" java -cp target/test-classes:target/classes:$(cat /tmp/cp.txt) org.facefit.tools.EditDragFrameRate 2</pre>
 */
public final class EditDragFrameRate {
    static final int STEPS = 120, STEP_PIXELS = 1, STEP_DELAY_MS = 4, DRAW_ONLY_FRAMES = 30, SHORT_DRAG_PIXELS = 20;

    public static void main(String[] args) throws Exception {
        int levels = args.length > 0 ? Integer.parseInt(args[0]) : 2;
        boolean whole = List.of(args).contains("--whole");
        boolean profileDrag = List.of(args).contains("--profile");
        int mouseHz = List.of(args).contains("--mouse-hz") ? Integer.parseInt(args[List.of(args).indexOf("--mouse-hz") + 1]) : 0;
        Dialogs.use(Dialogs.headless());
        Robot robot = new Robot();
        MainWindow w = FaceFitApp.open(List.of());
        on(() -> { w.view().onError(msg -> System.err.println("view error: " + msg)); return null; });
        if (!w.view().diagnostics().firstPaint().await(60, TimeUnit.SECONDS)) {
            System.err.println("the view drew no frame with the head in 60 s");
            System.exit(2);
        }
        waitForController(w, null);
        EditController first = on(() -> w.editTools().controller());
        Mesh head = levels == 0 ? null : Subdivision.loop(EmbeddedData.genericHead(), levels);
        if (head != null) {
            on(() -> { w.showMesh(head, "generic head, Loop ×" + levels); return null; });
            waitForController(w, first);
        }
        EditController c = on(() -> w.editTools().controller());
        MappingSession session = ((SessionEditModel) c.model()).session();
        int vertices = c.model().mesh().vertexCount();
        // Drag steps run on the editor's worker thread: the listener hears them there.
        List<Long> dragSteps = java.util.Collections.synchronizedList(new ArrayList<>());
        session.addListener(stage -> {
            if (stage == MappingSession.Stage.DRAG_STEP) dragSteps.add(session.timingsNanos().get(MappingSession.Stage.DRAG_STEP));
        });
        Vector3f peak = on(() -> {
            w.editTools().setMode(EditMode.TEMPLATE);
            FeatureTemplate t = c.model().template(MappingSession.MOUTH);
            Vector3d centre = t.frame().centre(new Vector3d());
            if (!whole) w.view().moveCamera(cam -> cam.target(centre.x, centre.y, centre.z).distance(12 * t.halfWidth()));
            ParabolicCurve3D cv = t.curve("middle1");
            double[] p = new double[3];
            cv.frame().toWorld(0, cv.w(), cv.h(), p, 0);
            return c.view().project(p[0], p[1], p[2]);
        });
        Thread.sleep(500);
        Point o = on(() -> w.view().getLocationOnScreen());
        int x = o.x + Math.round(peak.x), y = o.y + Math.round(peak.y);
        // Sample the view's frame times as frames appear.
        List<Long> frames = new ArrayList<>();
        Thread sampler = new Thread(() -> {
            int seen = w.view().diagnostics().paintCount();
            while (!Thread.currentThread().isInterrupted()) {
                int n = w.view().diagnostics().paintCount();
                if (n != seen) {
                    seen = n;
                    synchronized (frames) { frames.add(w.view().diagnostics().lastFrameNanos()); }
                }
                try { Thread.sleep(0, 200_000); } catch (InterruptedException e) { return; }
            }
        });
        int warmDrags = List.of(args).contains("--warm") ? 1 : 0;
        for (int d = 0; d < warmDrags; d++) {
            // An unmeasured drag first (a user drags many times; this one warms the JIT), then its release.
            robot.mouseMove(x, y);
            robot.waitForIdle();
            robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
            for (int k = 1; k <= STEPS; k++) {
                robot.mouseMove(x, y + (k <= STEPS / 2 ? -k : -(STEPS - k)) * STEP_PIXELS);
                robot.delay(STEP_DELAY_MS);
            }
            robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
            robot.waitForIdle();
            waitForIdleEditor(w);
        }
        robot.mouseMove(x, y);
        robot.waitForIdle();
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        int paints0 = w.view().diagnostics().paintCount();
        int surfaces0 = on(() -> w.view().diagnostics().surfaceDrawCount());
        int moves0 = w.editTools().viewMouse().handledMoves();
        long moveNanos0 = w.editTools().viewMouse().moveNanos();
        int steps0 = dragSteps.size();
        org.facefit.render.PassTimes dragPasses = new org.facefit.render.PassTimes();
        if (profileDrag) on(() -> { w.view().diagnostics().setPassTimes(dragPasses); return null; });
        sampler.start();
        long t0 = System.nanoTime();
        long up0 = java.lang.management.ManagementFactory.getRuntimeMXBean().getUptime();
        int sent = STEPS;
        if (mouseHz > 0) {
            sent = postedDrag(w, Math.round(peak.x), Math.round(peak.y), mouseHz);
        } else {
            for (int k = 1; k <= STEPS; k++) {
                int dy = k <= STEPS / 2 ? -k : -(STEPS - k);
                robot.mouseMove(x, y + dy * STEP_PIXELS);
                robot.delay(STEP_DELAY_MS);
                if (k == STEPS / 2) shot(robot, w, "drag-mid-" + vertices + (whole ? "-whole" : "") + ".png");
            }
        }
        robot.waitForIdle();
        long t1 = System.nanoTime();
        long up1 = java.lang.management.ManagementFactory.getRuntimeMXBean().getUptime();
        int paints = w.view().diagnostics().paintCount() - paints0;
        int surfaces = on(() -> w.view().diagnostics().surfaceDrawCount()) - surfaces0;
        int moves = w.editTools().viewMouse().handledMoves() - moves0;
        int stepsAtEnd = dragSteps.size();
        long moveNanos = w.editTools().viewMouse().moveNanos() - moveNanos0;
        sampler.interrupt();
        sampler.join();
        on(() -> { w.view().diagnostics().setPassTimes(null); return null; });
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        Thread.sleep(1500);
        shot(robot, w, "drag-rest-" + vertices + (whole ? "-whole" : "") + ".png");
        // A press while a release's untangle still runs (seconds at 51k): how soon the editor handles it.
        // The measured drag came back to its start (its untangle reuses the earlier map): drag up
        // SHORT_DRAG_PIXELS and release, then press on the moved curve at once.
        waitForIdleEditor(w);
        robot.mouseMove(x, y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        for (int k = 1; k <= SHORT_DRAG_PIXELS / 2; k++) {
            robot.mouseMove(x, y - 2 * k);
            robot.delay(20);
        }
        robot.delay(300);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        Thread.sleep(300);
        if (on(c::isBusy)) {
            // the whole window while the release untangles (the panel says so)
            java.awt.Rectangle r = on(w::getBounds);
            java.nio.file.Files.createDirectories(java.nio.file.Path.of("target", "screenshots"));
            javax.imageio.ImageIO.write(robot.createScreenCapture(r), "png", java.nio.file.Path.of("target", "screenshots", "untangling-" + vertices + ".png").toFile());
        }
        robot.mouseMove(x, y - SHORT_DRAG_PIXELS);
        String pressDuringUntangle = "the release's untangle had ended within 0.3 s: no press measured";
        if (on(c::isBusy)) {
            long p0 = System.nanoTime();
            robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
            long deadline = p0 + TimeUnit.SECONDS.toNanos(120);
            while (!on(() -> c.viewState().isDragging()) && System.nanoTime() < deadline) Thread.sleep(2);
            double handledMs = (System.nanoTime() - p0) / 1e6;
            robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
            robot.waitForIdle();
            long r0 = System.nanoTime();
            waitForIdleEditor(w);
            pressDuringUntangle = String.format("a press during the release's untangle started a drag after %.0f ms; that drag's own release then untangled in %.1f s",
                    handledMs, (System.nanoTime() - r0) / 1e9 - 0.7);
        }
        long stepSum = 0;
        List<Long> steps;
        synchronized (dragSteps) { steps = new ArrayList<>(dragSteps.subList(steps0, stepsAtEnd)); }
        for (long s : steps) stepSum += s;
        List<Long> drawFrames;
        synchronized (frames) { drawFrames = new ArrayList<>(frames); }
        // Draw alone: repaints with nothing changed.
        frames.clear();
        List<Long> still = new ArrayList<>();
        for (int i = 0; i < DRAW_ONLY_FRAMES; i++) {
            int before = w.view().diagnostics().paintCount();
            EventQueue.invokeAndWait(() -> w.view().repaint());
            waitForFrame(w, before);
            still.add(w.view().diagnostics().lastFrameNanos());
        }
        // The same while interacting (no multisampling; reduced resolution on large meshes), the surface
        // drawn each time (as in a frame after a drag step), and with it kept (a frame that moved only the overlays).
        List<String> fast = new ArrayList<>();
        for (double scale : new double[] {1.0, 0.75, 0.5, -0.5}) {
            boolean kept = scale < 0;
            on(() -> { w.view().scheduler().setInteractive(true); w.view().scheduler().setInteractiveScale(Math.abs(scale)); return null; });
            List<Long> fs = new ArrayList<>();
            for (int i = 0; i < DRAW_ONLY_FRAMES; i++) {
                int before = w.view().diagnostics().paintCount();
                EventQueue.invokeAndWait(() -> { if (!kept) w.view().diagnostics().redrawSurface(); w.view().scheduler().requestFrame(); });
                waitForFrame(w, before);
                fs.add(w.view().diagnostics().lastFrameNanos());
            }
            fast.add(String.format(kept ? "%.2f ms at scale %.2f with the surface kept" : "%.2f ms at scale %.2f", mean(fs), Math.abs(scale)));
        }
        // Per pass (each ends with glFinish): interactive frames at the view's own scale, and rest frames.
        List<String> passes = new ArrayList<>();
        for (String kind : new String[] {"interactive", "interactive (surface kept)", "rest"}) {
            boolean inter = kind.startsWith("interactive"), kept = kind.contains("kept");
            org.facefit.render.PassTimes pt = new org.facefit.render.PassTimes();
            on(() -> { w.view().scheduler().setInteractiveScale(Double.NaN); w.view().scheduler().setInteractive(inter); w.view().diagnostics().setPassTimes(pt); return null; });
            List<Long> paintsAll = new ArrayList<>();
            for (int i = 0; i < DRAW_ONLY_FRAMES; i++) {
                int before = w.view().diagnostics().paintCount();
                EventQueue.invokeAndWait(() -> { if (!kept) w.view().diagnostics().redrawSurface(); w.view().repaint(); });
                waitForFrame(w, before);
                paintsAll.add(w.view().diagnostics().lastPaintNanos());
            }
            on(() -> { w.view().diagnostics().setPassTimes(null); return null; });
            passes.add(String.format("%s frame, nothing changed, whole paint (lock + current + paintGL) %.2f ms: %s", kind, mean(paintsAll), pt.snapshot()));
        }
        on(() -> { w.view().scheduler().setInteractiveScale(Double.NaN); w.view().scheduler().setInteractive(false); return null; });
        double seconds = (t1 - t0) / 1e9;
        System.out.printf("vertices %d, triangles %d, view %s%n", vertices, c.model().mesh().triangleCount(), whole ? "whole head (front)" : "zoomed on the mouth");
        System.out.printf("drag: %.2f s, %d mouse positions sent (%s), %d handled by the editor, %d frames presented → %.1f fps; %d drag steps completed → %.1f steps/s%n",
                seconds, sent, mouseHz > 0 ? "posted, a " + mouseHz + " Hz mouse moving " + 2 * POSTED_PIXELS + " px in " + POSTED_SECONDS + " s" : "Robot", moves, paints, paints / seconds, steps.size(), steps.size() / seconds);
        System.out.printf("(the drag ran from %d to %d ms of the JVM's uptime)%n", up0, up1);
        System.out.printf("of the frames, %d drew the surface anew (%.1f per s), %d kept it (only the overlays changed)%n", surfaces, surfaces / seconds, paints - surfaces);
        System.out.printf("drag step (session, on the worker): mean %.2f ms over %d%n", stepSum / 1e6 / Math.max(1, steps.size()), steps.size());
        System.out.printf("event handling (state, overlays, submit; the step runs elsewhere): mean %.2f ms over %d%n", moveNanos / 1e6 / Math.max(1, moves), moves);
        System.out.printf("frame (upload + draw + swap) during drag: mean %.2f ms over %d%n", mean(drawFrames), drawFrames.size());
        System.out.printf("frame without changes (draw + swap): mean %.2f ms over %d%n", mean(still), still.size());
        System.out.printf("interactive frame without changes, no MSAA: %s (view %d×%d)%n", String.join(", ", fast), w.view().framebufferWidth(), w.view().framebufferHeight());
        if (profileDrag) System.out.printf("frames during drag, per pass (profiled run: frames are slower): %s%n", dragPasses.snapshot());
        for (String line : passes) System.out.println(line);
        System.out.println(pressDuringUntangle);
        Map<MappingSession.Stage, Long> tm = session.timingsNanos();
        System.out.printf("last drag step stages: deform %.2f ms, re-flatten %.2f ms, remap %.2f ms%n",
                tm.getOrDefault(MappingSession.Stage.DEFORM, 0L) / 1e6, tm.getOrDefault(MappingSession.Stage.REFLATTEN, 0L) / 1e6, tm.getOrDefault(MappingSession.Stage.REMAP, 0L) / 1e6);
        System.out.flush();
        exitWithWatchdog(w);
    }

    /**
     * Disposes the window and exits; if that has not finished after {@link #EXIT_WATCHDOG_S} seconds
     * (an exit once hung after the figures were printed, without a diagnosable stack), prints the Java
     * threads' stacks to stderr and halts, so that a scripted run always ends.
     */
    static void exitWithWatchdog(MainWindow w) throws Exception {
        Thread dog = new Thread(() -> {
            try {
                Thread.sleep(EXIT_WATCHDOG_S * 1000L);
            } catch (InterruptedException e) {
                return;
            }
            System.err.println("exit did not finish in " + EXIT_WATCHDOG_S + " s; threads:");
            for (Map.Entry<Thread, StackTraceElement[]> e : Thread.getAllStackTraces().entrySet()) {
                System.err.println("  " + e.getKey().getName() + " (" + e.getKey().getState() + ")");
                for (StackTraceElement f : e.getValue()) System.err.println("      at " + f);
            }
            System.err.flush();
            Runtime.getRuntime().halt(3);
        }, "exit-watchdog");
        dog.setDaemon(true);
        dog.start();
        EventQueue.invokeAndWait(w::dispose);
        System.exit(0);
    }

    static final int EXIT_WATCHDOG_S = 20;

    /** The posted drag (--mouse-hz): up this many pixels and back, in this many seconds. */
    static final int POSTED_PIXELS = 60;
    static final double POSTED_SECONDS = 2.0;

    /**
     * A drag as a real mouse gives it, without the Robot: the Robot's every move is a round trip to
     * the X server (which shares the two cores), so it sends only 25–45 positions per second under
     * load. Here the path (up {@link #POSTED_PIXELS} and back in {@link #POSTED_SECONDS}) is sampled
     * at {@code hz} and a MOUSE_DRAGGED event is posted to the view whenever the pixel changes (as X
     * reports motion); press and release stay real (Robot). Returns the events posted.
     */
    static int postedDrag(MainWindow w, int x, int y, int hz) throws Exception {
        java.awt.EventQueue q = java.awt.Toolkit.getDefaultToolkit().getSystemEventQueue();
        long t0 = System.nanoTime(), period = 1_000_000_000L / hz;
        int samples = (int) Math.round(POSTED_SECONDS * hz), last = 0, posted = 0;
        for (int k = 1; k <= samples; k++) {
            long due = t0 + k * period;
            long wait = due - System.nanoTime();
            if (wait > 0) Thread.sleep(wait / 1_000_000, (int) (wait % 1_000_000));
            double t = (double) k / samples;
            int dy = (int) Math.round(-POSTED_PIXELS * (t <= 0.5 ? 2 * t : 2 - 2 * t));
            if (dy == last && k < samples) continue;
            last = dy;
            q.postEvent(new java.awt.event.MouseEvent(w.view(), java.awt.event.MouseEvent.MOUSE_DRAGGED, System.currentTimeMillis(),
                    InputEvent.BUTTON1_DOWN_MASK, x, y + dy, 0, false, java.awt.event.MouseEvent.NOBUTTON));
            posted++;
        }
        return posted;
    }

    /** The 3D view as on screen, into target/screenshots/ (to look at the quality while dragging and at rest). */
    static void shot(Robot robot, MainWindow w, String name) throws Exception {
        java.awt.Rectangle r = on(() -> new java.awt.Rectangle(w.view().getLocationOnScreen(), w.view().getSize()));
        java.nio.file.Path dir = java.nio.file.Path.of("target", "screenshots");
        java.nio.file.Files.createDirectories(dir);
        javax.imageio.ImageIO.write(robot.createScreenCapture(r), "png", dir.resolve(name).toFile());
    }

    /** Waits for a frame after {@code before}; a view that stopped drawing (its paint failed) ends the tool with a message. */
    static void waitForFrame(MainWindow w, int before) throws InterruptedException {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
        while (w.view().diagnostics().paintCount() == before) {
            if (System.nanoTime() > end) {
                System.err.println("the view drew no frame in 30 s (see 'view error' above)");
                System.exit(2);
            }
            Thread.sleep(1);
        }
    }

    /** Waits until the editor has finished the end of a drag (the untangle after release runs in the background). */
    static void waitForIdleEditor(MainWindow w) throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(300);
        Thread.sleep(200);
        while (on(() -> w.editTools().controller().isBusy())) {
            if (System.nanoTime() > end) throw new IllegalStateException("the drag's end never finished");
            Thread.sleep(50);
        }
        Thread.sleep(500);
    }

    static double mean(List<Long> xs) {
        double s = 0;
        for (long v : xs) s += v;
        return xs.isEmpty() ? 0 : s / xs.size() / 1e6;
    }

    static void waitForController(MainWindow w, EditController not) throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(300);
        while (true) {
            EditController c = on(() -> w.editTools().controller());
            if (c != null && c != not) return;
            if (System.nanoTime() > end) throw new IllegalStateException("the mapping session never started");
            Thread.sleep(50);
        }
    }

    static <T> T on(Callable<T> c) throws Exception {
        return OnEdt.call(c);
    }
}
