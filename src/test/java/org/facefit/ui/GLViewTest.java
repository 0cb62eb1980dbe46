package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.*;

import java.awt.EventQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.JFrame;
import org.facefit.data.EmbeddedData;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** The GL canvas on its own: context creation with and without a multisampled visual, the pacing of requested frames and the kept surface. */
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
            frame[0] = new JFrame("GLViewTest");
            frame[0].add(view[0]);
            frame[0].setSize(320, 320);
            frame[0].setVisible(true);
            view[0].setMesh(EmbeddedData.genericHead());
        });
        try {
            assertTrue(view[0].firstPaint().await(PAINT_TIMEOUT_S, TimeUnit.SECONDS), "never drew; error: " + error.get());
            assertNull(error.get());
            // On X11 lwjgl3-awt settles for the nearest visual itself; elsewhere GLView retries without
            // multisampling (fellBackWithoutMultisampling). Either way a context must come out.
            assertTrue(view[0].effectiveSamples() < IMPOSSIBLE_SAMPLES, "samples " + view[0].effectiveSamples());
            assertTrue(view[0].glRenderer().contains("OpenGL"), view[0].glRenderer());
        } finally {
            EventQueue.invokeAndWait(frame[0]::dispose);
        }
    }

    /** Requests for this long, as fast as the event thread takes them. */
    static final long REQUEST_MS = 600;

    @Test
    void requestedFramesArePacedAndKeepAnUnchangedSurface() throws Exception {
        GLView[] view = new GLView[1];
        JFrame[] frame = new JFrame[1];
        EventQueue.invokeAndWait(() -> {
            view[0] = new GLView();
            frame[0] = new JFrame("GLViewTest pacing");
            frame[0].add(view[0]);
            frame[0].setSize(320, 320);
            frame[0].setVisible(true);
            view[0].setMesh(EmbeddedData.genericHead());
        });
        try {
            assertTrue(view[0].firstPaint().await(PAINT_TIMEOUT_S, TimeUnit.SECONDS), "never drew");
            EventQueue.invokeAndWait(() -> view[0].setInteractive(true));
            int paints0 = view[0].paintCount();
            int[] surfaces0 = new int[1];
            EventQueue.invokeAndWait(() -> surfaces0[0] = view[0].surfaceDrawCount());
            long end = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(REQUEST_MS);
            while (System.nanoTime() < end) {
                EventQueue.invokeAndWait(view[0]::requestFrame);
                Thread.sleep(1);
            }
            Thread.sleep(2 * GLView.FRAME_INTERVAL_MS);
            int paints = view[0].paintCount() - paints0;
            int[] surfaces = new int[1];
            EventQueue.invokeAndWait(() -> surfaces[0] = view[0].surfaceDrawCount() - surfaces0[0]);
            long cap = REQUEST_MS / GLView.FRAME_INTERVAL_MS + 2;
            assertTrue(paints >= 2, "requested frames were drawn: " + paints);
            assertTrue(paints <= cap, paints + " frames in " + REQUEST_MS + " ms: more than one per " + GLView.FRAME_INTERVAL_MS + " ms");
            assertTrue(surfaces[0] <= 1, "nothing changed between the frames: the surface is drawn at most once (for the first interactive frame), drawn " + surfaces[0]);
        } finally {
            EventQueue.invokeAndWait(frame[0]::dispose);
        }
    }
}
