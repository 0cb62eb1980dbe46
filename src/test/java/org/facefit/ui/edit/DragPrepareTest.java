package org.facefit.ui.edit;

import static org.junit.jupiter.api.Assertions.*;

import java.awt.EventQueue;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.project.Project;
import org.junit.jupiter.api.Test;

/**
 * {@link DragWorker#prepare}: a drag's window is built on the worker, not the calling (event) thread;
 * steps and model changes from other threads wait for it; and selecting a template in Template mode asks
 * for it ({@link EditController#setDragPreparer}).
 */
class DragPrepareTest {
    static final long TIMEOUT_S = 10;

    @Test
    void prepareRunsOnTheWorkerAndAStepSubmittedMeanwhileRunsAfterIt() throws Exception {
        List<String> log = java.util.Collections.synchronizedList(new ArrayList<>());
        CountDownLatch release = new CountDownLatch(1), started = new CountDownLatch(1), stepDone = new CountDownLatch(1);
        DragWorker w = new DragWorker(new DragWorker.Hooks() { });
        EventQueue.invokeAndWait(() -> {
            w.prepare(() -> {
                started.countDown();
                DragWorkerTest.await(release);
                log.add("prepare on " + (EventQueue.isDispatchThread() ? "edt" : Thread.currentThread().getName()));
            });
            w.submit(() -> log.add("step"), stepDone::countDown);
        });
        assertTrue(started.await(TIMEOUT_S, TimeUnit.SECONDS));
        Thread other = new Thread(() -> { w.awaitPrepared(); log.add("after await"); });
        other.start();
        Thread.sleep(50);
        assertTrue(log.isEmpty(), "nothing ran past the preparation: " + log);
        release.countDown();
        other.join(TimeUnit.SECONDS.toMillis(TIMEOUT_S));
        assertTrue(stepDone.await(TIMEOUT_S, TimeUnit.SECONDS));
        assertEquals("prepare on facefit-drag-step", log.get(0));
        assertTrue(log.containsAll(List.of("step", "after await")), log.toString());
        EventQueue.invokeAndWait(w::finish);
        w.shutdown();
    }

    @Test
    void aFailingPreparationIsDroppedAndDuringADragNoneStarts() throws Exception {
        DragWorker w = new DragWorker(new DragWorker.Hooks() { });
        List<String> log = java.util.Collections.synchronizedList(new ArrayList<>());
        CountDownLatch stepDone = new CountDownLatch(1);
        EventQueue.invokeAndWait(() -> {
            w.prepare(() -> { throw new IllegalArgumentException("no window"); });
            w.submit(() -> log.add("step"), stepDone::countDown);
            w.prepare(() -> log.add("prepare during drag"));
        });
        assertTrue(stepDone.await(TIMEOUT_S, TimeUnit.SECONDS));
        w.awaitPrepared();
        EventQueue.invokeAndWait(w::finish);
        assertEquals(List.of("step"), log);
        w.shutdown();
    }

    @Test
    void selectingATemplateInTemplateModeBuildsItsDragWindowOnTheWorker() throws Exception {
        MappingSession session = new MappingSession(Project.defaultProject(), EmbeddedData.genericHead(), 512, 512);
        SessionEditModel model = new SessionEditModel(session);
        List<String> asked = new ArrayList<>();
        EditController c = new EditController(model, null, e -> { });
        DragWorker w = new DragWorker(new DragWorker.Hooks() { });
        model.setBeforeChange(w::awaitPrepared);
        c.setDragPreparer(name -> { asked.add(name); w.prepare(() -> session.prepareDrag(name)); });
        String mouth = MappingSession.MOUTH;
        c.selectCurve(mouth, "middle1");
        assertEquals(List.of(), asked, "not in View mode");
        int builds = session.dragWindowBuilds();
        c.setMode(EditMode.TEMPLATE);
        assertEquals(List.of(mouth), asked.subList(0, 1));
        w.awaitPrepared();
        assertEquals(builds + 1, session.dragWindowBuilds(), "the mouth's window was built by the preparation");
        w.shutdown();
    }
}
