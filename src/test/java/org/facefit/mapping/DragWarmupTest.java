package org.facefit.mapping;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

/** {@link DragWarmup}: the whole throwaway drag runs, and it stops between steps when asked. */
class DragWarmupTest {
    @Test
    void runsEveryStepAndStopsWhenAsked() {
        assertEquals(DragWarmup.STEPS, DragWarmup.run(() -> false), "every step of the throwaway drag ran");
        assertEquals(0, DragWarmup.run(() -> true), "stopped before the first step");
        AtomicInteger asked = new AtomicInteger();
        // asked once after the session is built, then before every step: stop after 5 steps
        assertEquals(5, DragWarmup.run(() -> asked.incrementAndGet() > 6), "stopped between steps");
    }
}
