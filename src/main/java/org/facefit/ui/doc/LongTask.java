package org.facefit.ui.doc;

import java.awt.Component;
import java.io.InterruptedIOException;
import java.nio.channels.ClosedByInterruptException;
import java.util.List;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import javax.swing.JDialog;
import javax.swing.SwingWorker;

/**
 * Long work off the event thread (loading a big mesh, factoring at 200k vertices, mapping
 * precompute), with progress and a Cancel that really stops it. Based on {@link SwingWorker}.
 *
 * <p>The work gets a {@link Progress} and calls {@link Progress#check()} between stages (and inside
 * long loops): after Cancel it throws {@link Cancelled}, which ends the work. Cancel also interrupts
 * the worker thread, so blocking I/O and {@code Thread.sleep} stop too. Work that cannot be
 * interrupted (one big factorization in the core) finishes on its own; its result is then
 * <em>discarded</em> and the user is told so — the {@code onSuccess} callback never sees it.
 *
 * <p>A small dialog with a progress bar and Cancel appears when the work lasts longer than
 * {@link #dialogDelayMs} (default 700 ms), so short work does not flash a window. Failures become one
 * line through {@link Errors#describe(Throwable)} given to the {@code onError} callback (default: a
 * message dialog, or {@code System.err} where the {@link Dialogs} service shows none). Callbacks run on the event thread.
 */
public final class LongTask<T> {
    /** What the work reports through and checks for cancellation. */
    public interface Progress {
        /** Throws {@link Cancelled} once Cancel was pressed or the thread was interrupted. */
        void check() throws Cancelled;

        /** Progress in [0, 1] (negative: indeterminate) and what is going on, e.g. "Factoring…". */
        void update(double fraction, String stage);

        /** Whether Cancel was pressed (without throwing). */
        boolean cancelRequested();

        /**
         * Like {@link #check()} for callbacks that cannot throw checked exceptions, such as a
         * {@code MappingSession.Listener}: {@code session.addListener(stage -> progress.checkUnchecked())}
         * stops a precompute between its stages (the half-built session must then be dropped).
         */
        default void checkUnchecked() {
            if (cancelRequested() || Thread.currentThread().isInterrupted()) throw new CancelledUnchecked();
        }
    }

    /** Thrown by {@link Progress#checkUnchecked()} after Cancel. */
    public static final class CancelledUnchecked extends RuntimeException {
        public CancelledUnchecked() {
            super("cancelled", null, false, false);
        }
    }

    /** The work itself. */
    @FunctionalInterface
    public interface Work<T> {
        T run(Progress progress) throws Exception;
    }

    /** Thrown by {@link Progress#check()} after Cancel. */
    public static final class Cancelled extends Exception {
        public Cancelled() {
            super("cancelled", null, false, false);
        }
    }

    /** How the task ended. */
    public enum Outcome { RUNNING, SUCCEEDED, FAILED, CANCELLED, DISCARDED }

    private final Component owner;
    private final String title;
    private final Work<T> work;
    private Consumer<T> onSuccess = t -> { };
    private Consumer<String> onError;
    private Consumer<Outcome> onEnd = o -> { };
    private int dialogDelayMs = 700;
    private volatile boolean cancelled;
    private volatile Outcome outcome = Outcome.RUNNING;
    private volatile String message;
    private final CountDownLatch ended = new CountDownLatch(1);
    private Worker worker;
    private ProgressDialog dialog;

    private LongTask(Component owner, String title, Work<T> work) {
        this.owner = owner;
        this.title = title;
        this.work = work;
    }

    /** A task titled {@code title} ("Loading head.obj"); configure it, then {@link #start()}. */
    public static <T> LongTask<T> of(Component owner, String title, Work<T> work) {
        return new LongTask<>(owner, title, work);
    }

    public LongTask<T> onSuccess(Consumer<T> c) { onSuccess = c; return this; }
    /** Gets the one-line message of a failure (instead of the default dialog). */
    public LongTask<T> onError(Consumer<String> c) { onError = c; return this; }
    /** Called last, whatever the outcome. */
    public LongTask<T> onEnd(Consumer<Outcome> c) { onEnd = c; return this; }
    /** Delay before the progress dialog appears; negative: never show it. */
    public LongTask<T> dialogDelayMs(int ms) { dialogDelayMs = ms; return this; }

    /** Starts the work on a worker thread; call on the event thread. */
    public LongTask<T> start() {
        worker = new Worker();
        dialog = ProgressDialog.after(owner, title, dialogDelayMs, this::cancel);
        worker.execute();
        return this;
    }

    /** Asks the work to stop: sets the flag and interrupts the worker thread. Any thread. */
    public void cancel() {
        cancelled = true;
        Worker w = worker;
        if (w != null) w.interruptWorker();
    }

    public boolean isCancelled() { return cancelled; }
    public Outcome outcome() { return outcome; }
    /** The last message (failure, cancel or discard), or null. */
    public String message() { return message; }

    /** Waits until the task has ended and its callbacks have run (not on the event thread). */
    public boolean awaitEnd(long timeout, TimeUnit unit) throws InterruptedException {
        return ended.await(timeout, unit);
    }

    /** The progress dialog, once shown (tests). */
    JDialog dialog() { return dialog == null ? null : dialog.dialog(); }

    private record Step(double fraction, String stage) {
    }

    private final class Worker extends SwingWorker<T, Step> implements Progress {
        private volatile Thread thread;

        void interruptWorker() {
            Thread t = thread;
            if (t != null) t.interrupt();
        }

        @Override
        protected T doInBackground() throws Exception {
            thread = Thread.currentThread();
            try {
                return work.run(this);
            } finally {
                thread = null;
                Thread.interrupted(); // the pool thread must not stay interrupted
            }
        }

        @Override
        public void check() throws Cancelled {
            if (cancelled || Thread.currentThread().isInterrupted()) {
                cancelled = true;
                throw new Cancelled();
            }
        }

        @Override
        public boolean cancelRequested() { return cancelled; }

        @Override
        public void update(double fraction, String s) {
            publish(new Step(fraction, s));
        }

        @Override
        protected void process(List<Step> steps) {
            Step s = steps.get(steps.size() - 1);
            dialog.update(s.fraction(), s.stage());
        }

        @Override
        protected void done() {
            dialog.close();
            try {
                T result = get();
                if (cancelled) {
                    outcome = Outcome.DISCARDED;
                    message = title + ": cancelled; the work could not be stopped midway and its result was discarded";
                } else {
                    outcome = Outcome.SUCCEEDED;
                    onSuccess.accept(result);
                }
            } catch (ExecutionException e) {
                Throwable c = e.getCause();
                if (c instanceof Cancelled || c instanceof CancelledUnchecked
                        || (cancelled && (c instanceof InterruptedException || c instanceof InterruptedIOException
                        || c instanceof ClosedByInterruptException))) {
                    outcome = Outcome.CANCELLED;
                    message = title + ": cancelled";
                } else {
                    outcome = Outcome.FAILED;
                    message = Errors.describe(c);
                    if (onError != null) onError.accept(message);
                    else Errors.show(owner, title, message);
                }
            } catch (CancellationException e) {
                outcome = Outcome.CANCELLED;
                message = title + ": cancelled";
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            } finally {
                try {
                    onEnd.accept(outcome);
                } finally {
                    ended.countDown();
                }
            }
        }
    }
}
