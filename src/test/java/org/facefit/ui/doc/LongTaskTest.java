package org.facefit.ui.doc;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.EventQueue;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;

/** LongTask runs headless here (no dialog); its cancellation is what is tested. */
class LongTaskTest {
    static final long WAIT_S = 10;

    private static <T> LongTask<T> startOnEdt(LongTask<T> t) throws Exception {
        EventQueue.invokeAndWait(t::start);
        return t;
    }

    @Test
    void cancelStopsALoopThatChecks() throws Exception {
        AtomicLong iterations = new AtomicLong();
        CountDownLatch running = new CountDownLatch(1);
        AtomicBoolean succeeded = new AtomicBoolean();
        LongTask<Long> t = startOnEdt(LongTask.<Long>of(null, "Loop", p -> {
            while (true) {
                p.check();
                iterations.incrementAndGet();
                running.countDown();
            }
        }).onSuccess(x -> succeeded.set(true)));
        assertTrue(running.await(WAIT_S, TimeUnit.SECONDS));
        t.cancel();
        assertTrue(t.awaitEnd(WAIT_S, TimeUnit.SECONDS), "the loop ended after Cancel");
        assertEquals(LongTask.Outcome.CANCELLED, t.outcome());
        long after = iterations.get();
        Thread.sleep(100);
        assertEquals(after, iterations.get(), "no iteration after the task ended");
        assertTrue(!succeeded.get());
    }

    @Test
    void cancelStopsAMappingPrecomputeBetweenStages() throws Exception {
        // The real mapping session on the default project; Cancel is pressed when the first stage is done.
        java.util.List<org.facefit.mapping.MappingSession.Stage> stages = new java.util.concurrent.CopyOnWriteArrayList<>();
        LongTask<?>[] self = new LongTask<?>[1];
        LongTask<org.facefit.mapping.MappingSession> t = LongTask.<org.facefit.mapping.MappingSession>of(null, "Mapping", p -> {
            org.facefit.mapping.MappingSession s = new org.facefit.mapping.MappingSession(org.facefit.project.Project.defaultProject(),
                    org.facefit.data.EmbeddedData.genericHead(), 512, 512);
            s.addListener(stage -> {
                stages.add(stage);
                self[0].cancel();
                p.checkUnchecked();
            });
            s.precompute();
            return s;
        });
        self[0] = t;
        startOnEdt(t);
        assertTrue(t.awaitEnd(WAIT_S, TimeUnit.SECONDS));
        assertEquals(LongTask.Outcome.CANCELLED, t.outcome());
        assertEquals(1, stages.size(), "no stage after the one where Cancel was pressed: " + stages);
    }

    @Test
    void cancelInterruptsBlockingWork() throws Exception {
        CountDownLatch running = new CountDownLatch(1);
        LongTask<String> t = startOnEdt(LongTask.<String>of(null, "Sleep", p -> {
            running.countDown();
            Thread.sleep(60_000);
            return "woke";
        }));
        assertTrue(running.await(WAIT_S, TimeUnit.SECONDS));
        t.cancel();
        assertTrue(t.awaitEnd(WAIT_S, TimeUnit.SECONDS));
        assertEquals(LongTask.Outcome.CANCELLED, t.outcome());
    }

    @Test
    void resultOfUninterruptibleWorkIsDiscardedAfterCancel() throws Exception {
        CountDownLatch release = new CountDownLatch(1);
        CountDownLatch running = new CountDownLatch(1);
        AtomicReference<String> got = new AtomicReference<>();
        LongTask<String> t = startOnEdt(LongTask.<String>of(null, "Factor", p -> {
            running.countDown();
            // Like a core factorization: ignores interrupts and returns when it is done.
            while (true) {
                try {
                    if (release.await(WAIT_S, TimeUnit.SECONDS)) break;
                } catch (InterruptedException e) {
                    // keep going, as uninterruptible work would
                }
            }
            return "factors";
        }).onSuccess(got::set));
        assertTrue(running.await(WAIT_S, TimeUnit.SECONDS));
        t.cancel();
        release.countDown();
        assertTrue(t.awaitEnd(WAIT_S, TimeUnit.SECONDS));
        assertEquals(LongTask.Outcome.DISCARDED, t.outcome());
        assertNull(got.get(), "the result was not handed on");
        assertTrue(t.message().contains("discarded"), t.message());
    }

    @Test
    void successHandsTheResultOnTheEventThreadAndFailureIsOneLine() throws Exception {
        AtomicReference<String> got = new AtomicReference<>();
        AtomicBoolean onEdt = new AtomicBoolean();
        LongTask<String> ok = startOnEdt(LongTask.<String>of(null, "Ok", p -> {
            p.update(0.5, "half");
            return "done";
        }).onSuccess(s -> {
            got.set(s);
            onEdt.set(EventQueue.isDispatchThread());
        }));
        assertTrue(ok.awaitEnd(WAIT_S, TimeUnit.SECONDS));
        assertEquals("done", got.get());
        assertTrue(onEdt.get());

        AtomicReference<String> err = new AtomicReference<>();
        LongTask<String> bad = startOnEdt(LongTask.<String>of(null, "Bad", p -> {
            throw new java.nio.file.NoSuchFileException("/nowhere/head.obj");
        }).onError(err::set));
        assertTrue(bad.awaitEnd(WAIT_S, TimeUnit.SECONDS));
        assertEquals(LongTask.Outcome.FAILED, bad.outcome());
        assertEquals("/nowhere/head.obj: no such file", err.get());
    }
}
