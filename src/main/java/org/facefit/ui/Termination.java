package org.facefit.ui;

import java.awt.EventQueue;
import java.nio.file.Path;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.facefit.ui.view.StartupTiming;

/**
 * What the application does when the JVM is told to stop while the window is still open ({@code kill -TERM},
 * Ctrl+C in the terminal, a session logging out): a shutdown hook closes the window on the event thread
 * without the unsaved-changes prompt, which writes the document's recovery copy ({@code WindowDocument},
 * the autosave is flushed) and releases the 3D view's OpenGL objects and context (the canvas's
 * {@code removeNotify}). The hook waits at most {@link #CLOSE_BOUND_MS} for that: if the event thread does not
 * answer (it is the thread that called {@code System.exit}, or it hangs), the JVM still ends, keeping the last
 * periodic copy. A window that was already closed (the ordinary quit) makes the hook do nothing.
 */
final class Termination {
    /** The longest the hook waits for the event thread to close the window. */
    static final long CLOSE_BOUND_MS = 2_000;

    private final MainWindow window;
    private final CountDownLatch closed;

    private Termination(MainWindow window, CountDownLatch closed) {
        this.window = window;
        this.closed = closed;
    }

    /** Installs the hook for {@code window}; {@code closed} is counted down once the window has closed. */
    static void install(MainWindow window, CountDownLatch closed) {
        Runtime.getRuntime().addShutdownHook(new Thread(new Termination(window, closed)::run, "facefit-termination"));
    }

    private void run() {
        if (closed.getCount() == 0) return;
        StartupTiming.mark("stop requested with the window open");
        boolean[] dirty = new boolean[1];
        Path[] copy = new Path[1];
        EventQueue.invokeLater(() -> {
            dirty[0] = window.document().isDirty();
            copy[0] = window.documentFiles().autosave().session().projectFile();
            window.dispose();
        });
        boolean done;
        try {
            done = closed.await(CLOSE_BOUND_MS, TimeUnit.MILLISECONDS);
        } catch (InterruptedException e) {
            done = false;
        }
        if (!done) {
            System.err.println("facefit: stopping: the window did not close within " + CLOSE_BOUND_MS
                    + " ms; the last autosaved copy (if any) is kept in the recovery folder");
        } else if (dirty[0]) {
            System.err.println("facefit: stopping: the unsaved changes are kept in " + copy[0] + " (offered at the next start)");
        }
        StartupTiming.mark("window closed for the stop");
    }
}
