package org.facefit.ui.edit;

import java.util.function.Consumer;

/**
 * The editor's slow mapping work (the end of a drag: refactor, rebuild, untangle; moving a mesh
 * end) run through a {@link Background} while {@link #isBusy()}. A press meanwhile asks the work to
 * stop where it can ({@link #stop}) and is replayed once the work has ended.
 *
 * <p>Calling order: {@link #run} on the event thread; {@code done} runs there when the work ended,
 * then the newest press handed to {@link #stop}.
 */
final class BackgroundWork {
    private final EditController controller;
    private Background background = Background.SYNCHRONOUS;
    private boolean busy;
    private volatile boolean stopRequested;
    private Runnable afterBackground;

    BackgroundWork(EditController controller) {
        this.controller = controller;
    }

    Background background() { return background; }
    void setBackground(Background b) { background = b; }

    boolean isBusy() { return busy; }

    void setBusy(boolean b) {
        busy = b;
        controller.changed();
    }

    /** Read by the mapping's untangle (any thread): stop early. */
    boolean stopRequested() { return stopRequested; }

    /**
     * Runs {@code work} through the background while busy, then {@code done} on the event thread with
     * the failure's message (null: none), then a press that came meanwhile.
     */
    void run(Runnable work, Consumer<String> done) {
        setBusy(true);
        stopRequested = false;
        String[] failure = new String[1];
        background.run(() -> {
            try {
                work.run();
            } catch (RuntimeException e) {
                failure[0] = e.getMessage() == null ? e.toString() : e.getMessage();
            }
        }, () -> {
            busy = false;
            boolean stopped = stopRequested && controller.model().wasStopped();
            stopRequested = false;
            done.accept(failure[0]);
            if (failure[0] == null && stopped) controller.report("Untangle stopped for your next action: the folds show until it has run");
            controller.changed();
            Runnable next = afterBackground;
            afterBackground = null;
            if (next != null) next.run();
        });
    }

    /**
     * A press while busy: asks the work to stop early and runs {@code then} once it has ended (only
     * the newest {@code then} runs). False when nothing runs.
     */
    boolean stop(Runnable then) {
        if (!busy) return false;
        stopRequested = true;
        afterBackground = then;
        return true;
    }
}
