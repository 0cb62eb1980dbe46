package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.*;

import java.awt.EventQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.JFrame;
import org.facefit.data.EmbeddedData;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** The GL canvas on its own: context creation with and without a multisampled visual. */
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
}
