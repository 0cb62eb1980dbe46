package org.facefit.ui.edit;

import java.awt.EventQueue;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/**
 * {@link DragSteps} on one worker thread, so that a slow drag step never blocks the event thread: the
 * event thread records the mouse, moves the curve overlay and draws, while the worker runs the newest
 * step. Steps never overlap, and a step's {@code done} (which may read the model: tables, overlays)
 * runs on the event thread <em>between</em> steps — the next step starts only after it — so the model
 * is touched by one thread at a time. During a drag the mesh belongs to the worker: {@link Hooks#captured}
 * runs on the worker after each step to hand a copy to the renderer ({@code render.CornerFrames}).
 *
 * <p>All methods on the event thread.
 */
public final class DragWorker implements DragSteps {
    /** What the window does around the steps. */
    public interface Hooks {
        /** Event thread, before the first step of a drag: the worker owns the mesh from now on. */
        default void begin() { }

        /** Worker thread, after each step (the worker still owns the model): copy what the renderer needs. */
        default void captured() { }

        /** Event thread, after each step's {@code done}: show the newest step. */
        default void shown() { }

        /** Event thread, after {@link DragWorker#finish()}: the event thread owns the mesh again. */
        default void end() { }
    }

    private record Step(Runnable work, Runnable done) { }

    private final ExecutorService executor;
    private final Hooks hooks;
    private Step running, pending;
    private Future<Throwable> runningFuture;
    private boolean active;
    private int stepsRun;
    private volatile Future<?> preparing;
    private volatile Thread worker;

    public DragWorker(Hooks hooks) {
        this.hooks = hooks;
        executor = Executors.newSingleThreadExecutor(r -> {
            Thread t = new Thread(r, "facefit-drag-step");
            t.setDaemon(true);
            worker = t;
            return t;
        });
    }

    /**
     * Runs {@code work} (building a drag's data ahead of it, {@code MappingSession.prepareDrag}) on the
     * worker thread while no drag is active; a drag step submitted meanwhile runs after it. A failure is
     * dropped: the drag then builds what it needs itself. Code that changes the model from another
     * thread first calls {@link #awaitPrepared()}.
     */
    public void prepare(Runnable work) {
        if (active || executor.isShutdown()) return;
        preparing = executor.submit(() -> {
            try {
                work.run();
            } catch (RuntimeException e) {
                // Not fatal: the first drag step builds the window itself.
            }
        });
    }

    /** Waits until a {@link #prepare} has finished (at once on the worker itself, where none can be running). Any thread. */
    public void awaitPrepared() {
        Future<?> f = preparing;
        if (f == null || f.isDone() || Thread.currentThread() == worker) return;
        try {
            f.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (ExecutionException | CancellationException e) {
            // prepare swallows its own failures; nothing to report
        }
    }

    @Override
    public void submit(Runnable work, Runnable done) {
        Step s = new Step(work, done);
        if (!active) {
            active = true;
            hooks.begin();
        }
        if (running != null) {
            pending = s; // latest wins
            return;
        }
        start(s);
    }

    private void start(Step s) {
        running = s;
        runningFuture = executor.submit(() -> {
            Throwable failure = null;
            try {
                s.work().run();
                hooks.captured();
            } catch (RuntimeException | Error e) {
                failure = e;
            }
            EventQueue.invokeLater(() -> finished(s));
            return failure;
        });
    }

    /** Event thread: a step ended (ignored when {@link #finish()} already took it). */
    private void finished(Step s) {
        if (running != s) return;
        complete();
        hooks.shown();
        if (pending != null && running == null) {
            Step p = pending;
            pending = null;
            start(p);
        }
    }

    /** Collects the running step's result and runs its {@code done}. */
    private void complete() {
        Step s = running;
        Throwable failure;
        try {
            failure = runningFuture.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            failure = e;
        } catch (ExecutionException e) {
            failure = e.getCause();
        }
        running = null;
        runningFuture = null;
        stepsRun++;
        if (failure instanceof RuntimeException r) throw r;
        if (failure instanceof Error r) throw r;
        if (failure != null) throw new IllegalStateException("drag step interrupted", failure);
        s.done().run();
    }

    @Override
    public void finish() {
        try {
            if (running != null) complete();
            if (pending != null) {
                Step p = pending;
                pending = null;
                p.work().run();
                stepsRun++;
                p.done().run();
            }
        } finally {
            pending = null;
            if (active) {
                active = false;
                hooks.end();
            }
        }
    }

    /** Whether a step runs or waits. */
    public boolean busy() { return running != null || pending != null; }

    /** Steps applied so far (each submitted step is applied or replaced by a newer one). */
    public int stepsRun() { return stepsRun; }

    /** Stops the worker thread (the editor is dropped); call after {@link #finish()}. */
    public void shutdown() {
        executor.shutdown();
    }
}
