package org.facefit.ui.view;

import static org.junit.jupiter.api.Assertions.*;

import java.awt.EventQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.JFrame;
import org.facefit.data.EmbeddedData;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** The GL canvas on its own: context creation with and without a multisampled visual, requested frames collapsing and the kept surface. */
@Tag("window")
class GLViewTest {
    static final long PAINT_TIMEOUT_S = 30;
    /** More multisamples than any X visual offers. */
    static final int IMPOSSIBLE_SAMPLES = 256;

    @Test
    void anUnavailableMultisampleCountStillGivesAContextThatDraws() throws Exception {
        AtomicReference<String> error = new AtomicReference<>();
        GLView[] view = new GLView[1];
        JFrame[] frame = new JFrame[1];
        EventQueue.invokeAndWait(() -> {
            view[0] = new GLView(IMPOSSIBLE_SAMPLES);
            view[0].onError(error::set);
            frame[0] = showHead(view[0], "GLViewTest");
        });
        try {
            assertTrue(view[0].diagnostics().firstPaint().await(PAINT_TIMEOUT_S, TimeUnit.SECONDS), "never drew; error: " + error.get());
            assertNull(error.get());
            // On X11 lwjgl3-awt settles for the nearest visual itself; elsewhere GLView retries without
            // multisampling (fellBackWithoutMultisampling). Either way a context must come out.
            assertTrue(view[0].effectiveSamples() < IMPOSSIBLE_SAMPLES, "samples " + view[0].effectiveSamples());
            assertTrue(view[0].glRenderer().contains("OpenGL"), view[0].glRenderer());
        } finally {
            EventQueue.invokeAndWait(frame[0]::dispose);
        }
    }

    /** Event thread: {@code view} in a visible 320 × 320 frame, showing the embedded head. */
    private static JFrame showHead(GLView view, String title) {
        JFrame f = new JFrame(title);
        f.add(view);
        f.setSize(320, 320);
        f.setVisible(true);
        view.setMesh(EmbeddedData.genericHead());
        return f;
    }

    /** No frame for this long: the window's own first paints are over. */
    static final long QUIET_MS = 400;
    /** Frame requests and repaints made in one event-thread task. */
    static final int REQUESTS = 100;

    @Test
    void requestedFramesCollapseAndKeepAnUnchangedSurface() throws Exception {
        GLView[] view = new GLView[1];
        JFrame[] frame = new JFrame[1];
        EventQueue.invokeAndWait(() -> {
            view[0] = new GLView();
            frame[0] = showHead(view[0], "GLViewTest frames");
        });
        try {
            assertTrue(view[0].diagnostics().firstPaint().await(PAINT_TIMEOUT_S, TimeUnit.SECONDS), "never drew");
            EventQueue.invokeAndWait(() -> view[0].scheduler().setInteractive(true));
            // The window's own paint events (first show, expose) may still come: wait until none has for a while.
            long quietUntil = System.nanoTime() + TimeUnit.SECONDS.toNanos(PAINT_TIMEOUT_S);
            for (int seen = -1; seen != view[0].diagnostics().paintCount() && System.nanoTime() < quietUntil; ) {
                seen = view[0].diagnostics().paintCount();
                Thread.sleep(QUIET_MS);
                EventQueue.invokeAndWait(() -> { });
            }
            for (int round = 0; round < 3; round++) {
                int paints0 = view[0].diagnostics().paintCount();
                int[] surfaces = new int[1];
                EventQueue.invokeAndWait(() -> {
                    surfaces[0] = view[0].diagnostics().surfaceDrawCount();
                    for (int i = 0; i < REQUESTS; i++) {
                        view[0].scheduler().requestFrame();
                        view[0].repaint(); // while interacting: the same request
                    }
                });
                long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(PAINT_TIMEOUT_S);
                while (view[0].diagnostics().paintCount() == paints0 && System.nanoTime() < end) Thread.sleep(5);
                Thread.sleep(300); // time for any further (wrong) frame
                EventQueue.invokeAndWait(() -> { }); // and for the event queue to drain
                assertEquals(1, view[0].diagnostics().paintCount() - paints0, "round " + round + ": " + 2 * REQUESTS + " requests in one task draw one frame");
                int drawn = view[0].diagnostics().surfaceDrawCount() - surfaces[0];
                assertTrue(drawn <= (round == 0 ? 1 : 0), "round " + round + ": nothing changed, so after the first interactive frame the surface is kept (drawn " + drawn + ")");
            }
        } finally {
            EventQueue.invokeAndWait(frame[0]::dispose);
        }
    }
}
