package org.facefit.ui.scan;

import java.io.IOException;
import java.nio.file.Path;
import java.util.BitSet;
import java.util.Objects;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.facefit.scanner.CylindricalScan;
import org.facefit.scanner.Messages;
import org.facefit.scanner.ScanAssembler;
import org.facefit.scanner.ScanListener;
import org.facefit.scanner.ScanStore;
import org.facefit.scanner.ScannerClient;
import org.facefit.scanner.ScannerException;
import org.facefit.scanner.SerialLink;

/**
 * One scan (or the completion of a partial one) on its own thread, without any window: identify,
 * home, scan into a {@link ScanStore} folder (every step on disk as it arrives), re-request lost
 * steps, and assemble texture.png, face.png, range.pfm, points.ply when complete. The
 * {@link ScanPreview} is filled column by column from the steps on disk, so what the operator sees is
 * what was saved. {@link #cancel()} stops the scan; the steps received stay for a resume.
 *
 * <p>The {@link Listener} is called on the scan thread; the dialog forwards to the event thread.
 */
public final class ScanController {
    /** How a run ended. */
    public enum Outcome { COMPLETE, CANCELLED, FAILED }

    /** What the dialog shows. Called on the scan thread. */
    public interface Listener {
        default void status(String line) {
        }

        /** {@code done} of {@code total} steps on disk. */
        default void progress(int done, int total) {
        }

        default void warning(String line) {
        }

        /** The preview has new columns. */
        default void previewChanged() {
        }

        /** Last call: the outcome and one line for the operator. */
        default void finished(Outcome outcome, String message) {
        }
    }

    /** What to scan: a new scan of steps × rows into {@code folder}, or the resume of the partial scan there. */
    public record Job(Path folder, int steps, int rows, boolean resume) {
        public Job {
            Objects.requireNonNull(folder);
        }
    }

    private final SerialLink link;
    private final ScannerClient.Config config;
    private final Job job;
    private final Listener listener;
    private final CountDownLatch ended = new CountDownLatch(1);
    private final BitSet drawn = new BitSet();
    private volatile ScannerClient client;
    private volatile ScanPreview preview;
    private volatile boolean cancelled;
    private volatile Outcome outcome;
    private volatile String message;
    private volatile Messages.Ident ident;
    private Thread thread;

    public ScanController(SerialLink link, ScannerClient.Config config, Job job, Listener listener) {
        this.link = link;
        this.config = config;
        this.job = job;
        this.listener = listener == null ? new Listener() { } : listener;
    }

    /** Starts the scan thread. The preview exists once {@link Listener#status} said the store is ready. */
    public ScanController start() {
        thread = new Thread(this::run, "facefit-scan");
        thread.setDaemon(true);
        thread.start();
        return this;
    }

    /** Stops the scan (any thread); the scanner is told to CANCEL and the steps on disk are kept. */
    public void cancel() {
        cancelled = true;
        ScannerClient c = client;
        if (c != null) c.cancel();
    }

    public boolean awaitEnd(long timeout, TimeUnit unit) throws InterruptedException {
        return ended.await(timeout, unit);
    }

    /** The preview (null until the scan's size is known). */
    public ScanPreview preview() { return preview; }
    public Outcome outcome() { return outcome; }
    public String message() { return message; }
    public Messages.Ident ident() { return ident; }
    public Job job() { return job; }

    private void run() {
        try {
            ScannerClient c = new ScannerClient(link, config, new ScanListener() {
                @Override
                public void stateChanged(ScannerClient.State state) {
                    listener.status(label(state));
                }

                @Override
                public void progress(int done, int total) {
                    listener.progress(done, total);
                }

                @Override
                public void warning(String m) {
                    listener.warning(m);
                }
            });
            client = c;
            if (cancelled) c.cancel();
            ident = c.identify();
            listener.status(ident.model() + " (firmware " + ident.firmware() + ") on " + link.name());
            ScanStore store;
            if (job.resume()) {
                store = ScanStore.open(job.folder());
            } else {
                if (job.steps() > ident.maxSteps() || job.rows() > ident.maxRows()) {
                    end(Outcome.FAILED, "the scanner offers at most " + ident.maxSteps() + " steps × " + ident.maxRows() + " rows");
                    return;
                }
                store = ScanStore.create(job.folder(), job.steps(), job.rows(), ident);
            }
            preview = new ScanPreview(store.steps(), store.rows());
            drawNew(store); // a resumed scan shows what it already has
            Watcher w = new Watcher(store);
            w.start();
            ScannerClient.Result r;
            try {
                if (cancelled) {
                    end(Outcome.CANCELLED, "cancelled; " + store.completeCount() + " of " + store.steps()
                            + " steps kept in " + store.dir());
                    return;
                }
                c.home();
                r = job.resume() ? c.resume(store) : c.scan(store);
            } finally {
                w.stopAndJoin();
                drawNew(store);
            }
            if (r.state() == ScannerClient.State.CANCELLED) {
                end(Outcome.CANCELLED, "cancelled; " + r.complete() + " of " + r.steps() + " steps kept in " + store.dir()
                        + " (Resume completes it)");
                return;
            }
            listener.status("Assembling texture, range map and point cloud…");
            CylindricalScan scan = ScanAssembler.assemble(store);
            ScanAssembler.writeAll(scan, store.dir());
            end(Outcome.COMPLETE, "complete: " + r.steps() + " steps × " + store.rows() + " rows in " + store.dir()
                    + " (" + r.resent() + " resent, " + r.badFrames() + " bad frame(s))");
        } catch (ScannerException | IOException | RuntimeException e) {
            String m = e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
            end(cancelled ? Outcome.CANCELLED : Outcome.FAILED, m);
        }
    }

    private void end(Outcome o, String m) {
        outcome = o;
        message = m;
        try {
            listener.finished(o, m);
        } finally {
            ended.countDown();
        }
    }

    /** Draws the steps that are complete on disk and not drawn yet. Scan or watcher thread. */
    private synchronized void drawNew(ScanStore store) {
        boolean any = false;
        for (int s = 0; s < store.steps(); s++) {
            if (drawn.get(s) || !store.isComplete(s)) continue;
            try {
                preview.put(store.range(s), store.texture(s));
                drawn.set(s);
                any = true;
            } catch (IOException e) {
                // being written right now: drawn on the next round
            }
        }
        if (any) listener.previewChanged();
    }

    /** Polls the store while the client scans (the client's thread must not be slowed by reading files). */
    private final class Watcher extends Thread {
        private final ScanStore store;
        private volatile boolean stop;

        Watcher(ScanStore store) {
            super("facefit-scan-preview");
            setDaemon(true);
            this.store = store;
        }

        @Override
        public void run() {
            while (!stop) {
                drawNew(store);
                try {
                    Thread.sleep(50);
                } catch (InterruptedException e) {
                    return;
                }
            }
        }

        void stopAndJoin() {
            stop = true;
            interrupt();
            try {
                join(2000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }

    static String label(ScannerClient.State s) {
        return switch (s) {
            case IDLE -> "Idle";
            case IDENTIFYING -> "Identifying the scanner…";
            case HOMING -> "Homing the arm…";
            case SCANNING -> "Scanning…";
            case RESENDING -> "Asking again for lost steps…";
            case DONE -> "Scan received";
            case FAILED -> "Failed";
            case CANCELLED -> "Cancelled";
        };
    }
}
