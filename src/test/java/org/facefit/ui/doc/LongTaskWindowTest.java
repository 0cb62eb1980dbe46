package org.facefit.ui.doc;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Component;
import java.awt.Container;
import java.awt.EventQueue;
import java.util.concurrent.TimeUnit;
import javax.swing.AbstractButton;
import javax.swing.JDialog;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** The progress window of a LongTask (Xvfb): it appears for long work and its Cancel stops the work. */
@Tag("window")
class LongTaskWindowTest {
    static final long WAIT_S = 10;

    static AbstractButton find(Container c, String name) {
        for (Component k : c.getComponents()) {
            if (k instanceof AbstractButton b && name.equals(b.getName())) return b;
            if (k instanceof Container cc) {
                AbstractButton b = find(cc, name);
                if (b != null) return b;
            }
        }
        return null;
    }

    @Test
    void cancelButtonStopsTheWork() throws Exception {
        LongTask<Void> t = LongTask.<Void>of(null, "Factoring", p -> {
            for (int i = 0; ; i++) {
                p.check();
                p.update((i % 1000) / 1000.0, "step " + i);
                Thread.onSpinWait();
            }
        }).dialogDelayMs(50);
        EventQueue.invokeAndWait(t::start);
        JDialog[] d = new JDialog[1];
        long until = System.nanoTime() + TimeUnit.SECONDS.toNanos(WAIT_S);
        while (d[0] == null && System.nanoTime() < until) {
            Thread.sleep(20);
            EventQueue.invokeAndWait(() -> d[0] = t.dialog() != null && t.dialog().isShowing() ? t.dialog() : null);
        }
        assertNotNull(d[0], "the progress window appeared");
        EventQueue.invokeAndWait(() -> find(d[0].getContentPane(), "progress.cancel").doClick());
        assertTrue(t.awaitEnd(WAIT_S, TimeUnit.SECONDS));
        assertEquals(LongTask.Outcome.CANCELLED, t.outcome());
        boolean[] showing = {true};
        EventQueue.invokeAndWait(() -> showing[0] = d[0].isShowing());
        assertFalse(showing[0], "the window went away");
    }
}
