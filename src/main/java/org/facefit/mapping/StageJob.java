package org.facefit.mapping;

import java.util.concurrent.ExecutionException;
import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.ForkJoinTask;
import java.util.function.Supplier;

/**
 * A precompute stage run on its own thread while the calling thread does another that does not
 * depend on it (the session's three factorizations — flattening, interior constraints, rest of the
 * head — read the same mesh and region and write nothing shared). The result, or the stage's
 * exception as thrown, is taken by {@link #join}. The thread is a daemon, so an abandoned job does
 * not keep the process alive.
 *
 * <p>The work's own parallel streams (the solver's paired solves, the weights' rows) run on a pool
 * of the job's own ({@link #POOL_THREADS} workers, ended with the job), not on the common pool that
 * the caller's parallel stages use: on two cores the common pool has one worker, and a thread that
 * waits there for a part the busy worker holds spins in the pool's help loop (measured with JFR:
 * about 7 % of the precompute's samples at 205k).
 *
 * <p>Calling order: {@link #start}, the caller's own work, {@link #join} (or {@link #await} first).
 */
final class StageJob<T> {
    /** Workers of a job's own pool. */
    static final int POOL_THREADS = 2;

    private final Thread thread;
    private Supplier<T> deferred;
    private T result;
    private Throwable failure;
    private long nanos;

    private StageJob(String name, Supplier<T> work) {
        thread = new Thread(body(work), "facefit-" + name);
        thread.setDaemon(true);
    }

    /**
     * Starts {@code work} on a new thread named {@code facefit-<name>}; with {@code concurrent} false
     * it runs on the caller's thread at {@link #await} instead (the stages one after the other).
     */
    static <T> StageJob<T> start(String name, Supplier<T> work, boolean concurrent) {
        StageJob<T> job = new StageJob<>(name, work);
        if (concurrent) job.thread.start();
        else job.deferred = work;
        return job;
    }

    /**
     * Waits for the job and returns its result; rethrows its unchecked exception or error as it was
     * thrown (so a caller sees the same one-line message as if it had run the stage itself).
     */
    T join() {
        await();
        if (failure instanceof RuntimeException r) throw r;
        if (failure instanceof Error e) throw e;
        if (failure != null) throw new IllegalStateException(failure);
        return result;
    }

    /** Waits for the job to end, whatever its outcome (an interrupt is kept for the caller, not acted on). */
    void await() {
        if (deferred != null) {
            Runnable r = body(deferred);
            deferred = null;
            r.run();
            return;
        }
        boolean interrupted = false;
        while (true) {
            try {
                thread.join();
                break;
            } catch (InterruptedException e) {
                interrupted = true;
            }
        }
        if (interrupted) Thread.currentThread().interrupt();
    }

    private Runnable body(Supplier<T> work) {
        return () -> {
            long t0 = System.nanoTime();
            ForkJoinPool pool = new ForkJoinPool(POOL_THREADS);
            try {
                // the work's own throwable is kept (the pool would hand back a copy)
                ForkJoinTask<?> task = pool.submit(() -> {
                    try {
                        result = work.get();
                    } catch (Throwable e) {
                        failure = e;
                    }
                });
                boolean interrupted = false;
                while (true) {
                    try {
                        task.get();
                        break;
                    } catch (InterruptedException e) {
                        interrupted = true;
                    } catch (ExecutionException e) {
                        if (failure == null) failure = e.getCause();
                        break;
                    }
                }
                if (interrupted) Thread.currentThread().interrupt();
            } finally {
                pool.shutdown();
            }
            nanos = System.nanoTime() - t0;
        };
    }

    /** How long the job's own work took, nanoseconds (valid after {@link #join}). */
    long nanos() { return nanos; }
}
