package org.facefit.ui.edit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.EventQueue;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/** {@link DragWorker} without a window (the event queue runs headless): latest wins, done between steps, finish applies the last. */
class DragWorkerTest {
    static final long TIMEOUT_S = 10;

    @Test
    void whileAStepRunsNewerSubmissionsReplaceTheWaitingOneAndFinishAppliesTheLast() throws Exception {
        List<String> log = java.util.Collections.synchronizedList(new ArrayList<>());
        List<String> hooks = java.util.Collections.synchronizedList(new ArrayList<>());
        CountDownLatch release = new CountDownLatch(1), started = new CountDownLatch(1);
        DragWorker w = new DragWorker(new DragWorker.Hooks() {
            @Override public void begin() { hooks.add("begin"); }
            @Override public void end() { hooks.add("end"); }
        });
        EventQueue.invokeAndWait(() -> {
            w.submit(() -> {
                started.countDown();
                await(release);
                log.add("work 1 on " + (EventQueue.isDispatchThread() ? "edt" : "worker"));
            }, () -> log.add("done 1"));
            for (int k = 2; k <= 4; k++) {
                int n = k;
                w.submit(() -> log.add("work " + n), () -> log.add("done " + n));
            }
            assertTrue(w.busy());
        });
        assertTrue(started.await(TIMEOUT_S, TimeUnit.SECONDS));
        release.countDown();
        EventQueue.invokeAndWait(w::finish);
        EventQueue.invokeAndWait(() -> { }); // a stale "step ended" event is ignored
        assertEquals(List.of("work 1 on worker", "done 1", "work 4", "done 4"), log, "2 and 3 were replaced by 4");
        assertEquals(List.of("begin", "end"), hooks);
        assertFalse(w.busy());
        assertEquals(2, w.stepsRun());
        w.shutdown();
    }

    @Test
    void aStepsDoneRunsOnTheEventThreadBeforeTheNextStepStarts() throws Exception {
        List<String> log = java.util.Collections.synchronizedList(new ArrayList<>());
        CountDownLatch all = new CountDownLatch(2);
        DragWorker w = new DragWorker(new DragWorker.Hooks() { });
        CountDownLatch release = new CountDownLatch(1);
        EventQueue.invokeAndWait(() -> {
            w.submit(() -> { await(release); log.add("work a"); }, () -> { log.add("done a " + EventQueue.isDispatchThread()); all.countDown(); });
            w.submit(() -> log.add("work b"), () -> { log.add("done b " + EventQueue.isDispatchThread()); all.countDown(); });
        });
        release.countDown();
        assertTrue(all.await(TIMEOUT_S, TimeUnit.SECONDS));
        assertEquals(List.of("work a", "done a true", "work b", "done b true"), log);
        EventQueue.invokeAndWait(w::finish);
        w.shutdown();
    }

    /** Waits up to the test's timeout for the latch (interrupts are kept). */
    static void await(CountDownLatch l) {
        try {
            l.await(TIMEOUT_S, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
