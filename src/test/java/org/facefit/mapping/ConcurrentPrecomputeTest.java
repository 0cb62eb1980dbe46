package org.facefit.mapping;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.concurrent.atomic.AtomicReference;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.junit.jupiter.api.Test;

/** The precompute's independent factorizations on their own threads ({@link StageJob}). */
class ConcurrentPrecomputeTest {
    static final int SIZE = 512;

    /**
     * The default project (with interior constraints) on the embedded head: the linear map and the
     * untangled map are bit for bit those of the stages run one after the other (each stage's
     * arithmetic is unchanged; only when it runs differs), and so is a texture-point remap after it.
     */
    @Test
    void sameMapsBitForBitAsTheStagesOneAfterTheOther() {
        MappingSession concurrent = session(true), serial = session(false);
        assertTrue(concurrent.interiorConstraintIds().size() > 0, "the default project has interior constraints");
        assertArrayEquals(serial.linearUvs(), concurrent.linearUvs());
        assertArrayEquals(serial.uvs(), concurrent.uvs());
        int id = concurrent.controlIds()[0];
        double x = 200, y = 300;
        concurrent.moveTexturePoint(id, x, y);
        serial.moveTexturePoint(id, x, y);
        assertArrayEquals(serial.linearUvs(), concurrent.linearUvs());
    }

    /**
     * A mouth drag released: the end of the drag (flattening refactored and M rebuilt on this
     * thread, the interior constraints and the rest of the head on their own) gives the same maps
     * bit for bit as the stages one after the other.
     */
    @Test
    void dragReleaseSameMapsBitForBit() {
        MappingSession concurrent = session(true), serial = session(false);
        for (MappingSession s : new MappingSession[] {concurrent, serial}) {
            s.solve();
            s.fitTemplates();
            double[] p = s.templateParameters(MappingSession.MOUTH);
            p[0] *= 1.06;
            s.setTemplateParameters(MappingSession.MOUTH, p);
            s.endDrag();
        }
        assertArrayEquals(serial.linearUvs(), concurrent.linearUvs());
        assertArrayEquals(serial.uvs(), concurrent.uvs());
        assertArrayEquals(serial.mesh().positions(), concurrent.mesh().positions());
    }

    /** Every precompute stage is timed and told to the listeners, in order, on the caller's thread. */
    @Test
    void stagesTimedAndToldInOrder() {
        MappingSession s = session(true);
        StringBuilder order = new StringBuilder();
        Thread caller = Thread.currentThread();
        AtomicReference<Thread> other = new AtomicReference<>();
        s.addListener(st -> {
            order.append(st).append(' ');
            if (Thread.currentThread() != caller) other.set(Thread.currentThread());
        });
        s.precompute();
        assertEquals("CONTOURS REGION FLATTEN LINEAR_MAP EXTENSION_FACTOR ", order.toString());
        assertSame(null, other.get(), "listeners are told on the caller's thread");
        for (MappingSession.Stage st : new MappingSession.Stage[] {MappingSession.Stage.FLATTEN, MappingSession.Stage.LINEAR_MAP,
                MappingSession.Stage.EXTENSION_FACTOR}) {
            assertTrue(s.timingsNanos().get(st) > 0, st + " timed");
        }
    }

    /** A job's failure reaches the caller as thrown (same exception, same one-line message); its result otherwise. */
    @Test
    void jobResultsAndFailuresReachTheCaller() {
        for (boolean concurrent : new boolean[] {true, false}) {
            IllegalArgumentException bad = new IllegalArgumentException("the face region shares no boundary loop");
            StageJob<Integer> failing = StageJob.start("test-failing", () -> { throw bad; }, concurrent);
            StageJob<Integer> fine = StageJob.start("test-fine", () -> 42, concurrent);
            assertSame(bad, assertThrows(IllegalArgumentException.class, failing::join));
            assertEquals(42, fine.join());
            assertFalse(fine.nanos() < 0);
        }
    }

    private static MappingSession session(boolean concurrent) {
        Mesh head = EmbeddedData.genericHead();
        return new MappingSession(Project.defaultProject(), head, SIZE, SIZE).concurrentPrecompute(concurrent);
    }
}
