package org.facefit.linalg;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.concurrent.ForkJoinPool;
import java.util.function.IntConsumer;

/**
 * Fork-join of the linear algebra's parallel parts on the common pool's workers, named
 * explicitly: with a common-pool parallelism of one (two cores) {@link CompletableFuture#runAsync(Runnable)}
 * would start a new thread for every task, which costs more than a small task.
 */
final class Jobs {
    private Jobs() {
    }

    /** Whether running parts on a second thread can pay: the machine has more than one core. */
    static boolean parallel() {
        return Runtime.getRuntime().availableProcessors() > 1;
    }

    /** Runs job(0) .. job(count − 1), job(0) on the calling thread and the others on the common pool; rethrows the first failure. */
    static void run(int count, IntConsumer job) {
        List<CompletableFuture<Void>> jobs = new ArrayList<>();
        for (int t = 1; t < count; t++) {
            int part = t;
            jobs.add(CompletableFuture.runAsync(() -> job.accept(part), ForkJoinPool.commonPool()));
        }
        RuntimeException failure = null;
        try {
            if (count > 0) job.accept(0);
        } catch (RuntimeException e) {
            failure = e;
        }
        for (CompletableFuture<Void> j : jobs) {
            try {
                j.join();
            } catch (CompletionException e) {
                if (failure == null) failure = e.getCause() instanceof RuntimeException r ? r : new IllegalStateException(e.getCause());
            }
        }
        if (failure != null) throw failure;
    }

    /** Runs {@code here} on the calling thread and {@code there} on the common pool, and waits for both. */
    static void both(Runnable here, Runnable there) {
        run(2, t -> (t == 0 ? here : there).run());
    }
}
