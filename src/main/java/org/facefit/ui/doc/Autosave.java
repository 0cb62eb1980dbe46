package org.facefit.ui.doc;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Path;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import org.facefit.project.ProjectIO;

/**
 * Writes the dirty document to the recovery folder ({@link RecoveryStore.Session}) every
 * {@code intervalSeconds} and soon after a burst of {@code burstEdits} edits, so a crash loses at most
 * that much work. The JSON is made on the event thread (the project is not thread-safe) and written
 * on a background thread, atomically. When the document is saved or replaced by a clean one, the
 * copy is deleted; {@link #cleanExit()} deletes it for good.
 */
public final class Autosave {
    private final ProjectDocument doc;
    private final RecoveryStore.Session session;
    private final int burstEdits;
    private final Timer interval;
    private final Timer soon;
    private final ExecutorService writer = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "facefit-autosave");
        t.setDaemon(true);
        return t;
    });
    private final ProjectDocument.Listener listener = this::documentChanged;
    private Consumer<String> onProblem = m -> System.err.println("facefit: autosave: " + m);
    private long writtenRevision = -1;
    private int editsSinceWrite;
    private Future<?> lastWrite;
    private boolean stopped;

    public Autosave(ProjectDocument doc, RecoveryStore.Session session, int intervalSeconds, int burstEdits) {
        this.doc = doc;
        this.session = session;
        this.burstEdits = Math.max(1, burstEdits);
        interval = new Timer(Math.max(1, intervalSeconds) * 1000, e -> saveNow());
        interval.setRepeats(true);
        soon = new Timer(300, e -> saveNow());
        soon.setRepeats(false);
    }

    /** Starts the timers and listens to the document; event thread. */
    public Autosave start() {
        doc.addListener(listener);
        interval.start();
        return this;
    }

    /** Where a failed write is reported (default: stderr); one line. */
    public void onProblem(Consumer<String> c) { onProblem = c; }

    public RecoveryStore.Session session() { return session; }

    private void documentChanged(ProjectDocument d, ProjectDocument.Change c) {
        if (c == ProjectDocument.Change.EDITED) {
            if (++editsSinceWrite >= burstEdits) soon.restart();
        } else if (!d.isDirty()) {
            // Saved, or replaced by a clean document: nothing to recover.
            discardCopy();
        } else {
            saveNow(); // a restored (dirty) document: keep it safe at once
        }
    }

    /** Writes the copy now if the document is dirty and changed since the last copy; event thread. */
    public void saveNow() {
        if (stopped) return;
        if (!doc.isDirty()) return;
        if (doc.revision() == writtenRevision) return;
        byte[] bytes;
        try {
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            ProjectIO.write(doc.project(), out);
            bytes = out.toByteArray();
        } catch (IOException | RuntimeException e) {
            onProblem.accept(Errors.describe(e));
            return;
        }
        writtenRevision = doc.revision();
        editsSinceWrite = 0;
        Path original = doc.file().orElse(null);
        String title = doc.displayName();
        lastWrite = writer.submit(() -> {
            try {
                session.write(bytes, original, title);
            } catch (IOException e) {
                SwingUtilities.invokeLater(() -> onProblem.accept("could not write the recovery copy: " + Errors.describe(e)));
            }
        });
    }

    private void discardCopy() {
        writtenRevision = -1;
        editsSinceWrite = 0;
        lastWrite = writer.submit(() -> {
            try {
                session.deleteCopy();
            } catch (IOException e) {
                // a stale copy is harmless: it is offered once and can be discarded
            }
        });
    }

    /** Waits for the writes queued so far (tests; and before exit). */
    public void flush() {
        if (writer.isShutdown()) return;
        Future<?> f = writer.submit(() -> { });
        try {
            f.get(10, TimeUnit.SECONDS);
        } catch (Exception e) {
            // nothing more to do
        }
    }

    /** Stops the timers, waits for pending writes and deletes the copy and the lock (the user chose). */
    public void cleanExit() {
        stop();
        writer.submit(() -> {
            try {
                session.close();
            } catch (IOException e) {
                // nothing to do at exit
            }
        });
        writer.shutdown();
        try {
            writer.awaitTermination(10, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** Stops writing (the copy stays on disk). */
    public void stop() {
        stopped = true;
        interval.stop();
        soon.stop();
        doc.removeListener(listener);
    }

    /** Test hook: stops like a crash would — the copy stays and the lock is released. */
    void simulateCrash() throws IOException {
        stop();
        flush();
        writer.shutdownNow();
        session.abandon();
    }
}
