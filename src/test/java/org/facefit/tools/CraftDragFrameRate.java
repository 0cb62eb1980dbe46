package org.facefit.tools;

import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import org.facefit.craft.CraftSession;
import org.facefit.craft.PullMode;
import org.facefit.facespace.ContourCurve;
import org.facefit.ui.FaceFitApp;
import org.facefit.ui.MainWindow;
import org.facefit.ui.craft.CraftMode;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.OnEdt;
import org.joml.Vector3f;

/**
 * Measures the frame rate of a pull in Craft mode in the real window (run under Xvfb, not a test:
 * numbers go to docs/benchmarks/craft.md). A Robot presses on the nose curve's middle handle of the
 * 3k standard face and drags it up and back down, one pixel every {@value #STEP_DELAY_MS} ms, in
 * each mode given (default: global, working-region); reported per drag: frames presented per second
 * of drag, pointer moves handled, and the mean of the pull steps (CraftSession.drag on the event
 * thread). An unmeasured drag warms the JIT first.
 *
 * <pre>xvfb-run -a -s "-screen 0 1600x1000x24" java -cp target/test-classes:target/facefit.jar \
 *     org.facefit.tools.CraftDragFrameRate global working-region [--profile]</pre>
 */
public final class CraftDragFrameRate {
    static final int STEPS = 120, STEP_PIXELS = 1, STEP_DELAY_MS = 4;
    /** {@code --profile}: the measured drags also time the view's passes (slower frames). */
    static boolean profile;

    public static void main(String[] args) throws Exception {
        List<String> modes = new java.util.ArrayList<>(List.of(args));
        profile = modes.remove("--profile");
        if (modes.isEmpty()) modes = List.of("global", "working-region");
        Dialogs.use(Dialogs.headless());
        Robot robot = new Robot();
        MainWindow w = FaceFitApp.open(List.of());
        if (!w.view().diagnostics().firstPaint().await(60, TimeUnit.SECONDS)) fail("the main view drew no frame in 60 s");
        CraftMode craft = on(w::craftMode);
        on(() -> { craft.setActive(true); return null; });
        craft.loading().get(120, TimeUnit.SECONDS);
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        while (!on(craft::isReady)) if (System.nanoTime() > end) fail("Craft mode did not get ready");
        if (!craft.view().diagnostics().firstPaint().await(60, TimeUnit.SECONDS)) fail("the craft view drew no frame");
        CraftSession s = on(craft::session);
        int[] chain = s.face().curve(ContourCurve.NOSE);
        int v = chain[chain.length / 2];
        Thread.sleep(500);
        System.out.printf("face: %d vertices, %d triangles; view %d×%d%n", s.mesh().vertexCount(), s.mesh().triangleCount(),
                craft.view().getWidth(), craft.view().getHeight());
        for (String m : modes) {
            PullMode mode = PullMode.parse(m);
            EventQueue.invokeAndWait(() -> selectMode(craft, mode));
            drag(robot, craft, s, v, false);
            drag(robot, craft, s, v, true);
            EventQueue.invokeAndWait(() -> w.document().undo());
            EventQueue.invokeAndWait(() -> w.document().undo());
        }
        EventQueue.invokeAndWait(w::dispose);
        System.exit(0);
    }

    private static void selectMode(CraftMode craft, PullMode mode) {
        for (int i = 0; i < craft.menu().menu().getItemCount(); i++) {
            javax.swing.JMenuItem it = craft.menu().menu().getItem(i);
            if (it != null && ("craft.mode." + mode.id()).equals(it.getName())) it.doClick();
        }
    }

    private static void drag(Robot robot, CraftMode craft, CraftSession s, int v, boolean report) throws Exception {
        Vector3f px = on(() -> {
            double[] p = s.mesh().positions();
            return craft.view().camera().project(p[3 * v], p[3 * v + 1], p[3 * v + 2], craft.view().getWidth(), craft.view().getHeight(),
                    new Vector3f());
        });
        Point o = on(() -> craft.view().getLocationOnScreen());
        int x = o.x + Math.round(px.x), y = o.y + Math.round(px.y);
        robot.mouseMove(x, y);
        robot.waitForIdle();
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        if (!on(s::isPulling)) fail("the press at the nose handle did not start a pull");
        int paints0 = craft.view().diagnostics().paintCount();
        long[] steps0 = on(craft::pullStepTimes);
        org.facefit.render.PassTimes passes = new org.facefit.render.PassTimes();
        if (report && profile) on(() -> { craft.view().diagnostics().setPassTimes(passes); return null; });
        long t0 = System.nanoTime();
        for (int k = 1; k <= STEPS; k++) {
            int dy = k <= STEPS / 2 ? -k : -(STEPS - k) - 1;
            robot.mouseMove(x, y + dy * STEP_PIXELS);
            robot.delay(STEP_DELAY_MS);
        }
        robot.waitForIdle();
        double seconds = (System.nanoTime() - t0) / 1e9;
        int paints = craft.view().diagnostics().paintCount() - paints0;
        long[] steps1 = on(craft::pullStepTimes);
        long n = steps1[0] - steps0[0];
        on(() -> { craft.view().diagnostics().setPassTimes(null); return null; });
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        if (!report) return;
        String mode = on(() -> s.gestures().get(s.gestures().size() - 1).mode().id());
        System.out.printf("%s: drag %.2f s, %d mouse positions sent, %d pull steps (mean %.2f ms: solve + overlays + panel), %d frames"
                + " presented → %.1f frames/s; last frame (upload + draw + swap) %.2f ms%n", mode, seconds, STEPS, n,
                (steps1[1] - steps0[1]) / 1e6 / Math.max(1, n), paints, paints / seconds,
                craft.view().diagnostics().lastFrameNanos() / 1e6);
        if (profile) System.out.println("  passes: " + passes.snapshot());
    }

    private static void fail(String why) {
        System.err.println(why);
        System.exit(2);
    }

    private static <T> T on(Callable<T> c) throws Exception {
        return OnEdt.call(c);
    }
}
