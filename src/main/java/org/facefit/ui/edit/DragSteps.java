package org.facefit.ui.edit;

/**
 * Runs the steps of a drag whose work is slow (a template drag step: deform, re-flatten, remap).
 * Called on the event thread. {@link #submit} hands over one step: {@code work} changes the model,
 * {@code done} runs afterwards on the event thread (report, refresh); while a step runs, a newer
 * submission replaces one still waiting (latest wins), so the mouse is never queued behind old
 * positions. {@link #finish()} returns once no step runs any more and the last submitted one has been
 * applied: a release never loses the final mouse position.
 */
public interface DragSteps {
    void submit(Runnable work, Runnable done);

    /** Waits for a running step, then runs a waiting one on the caller, with its {@code done}. */
    void finish();

    /** Runs each step at once on the calling thread (headless tests, the old behaviour). */
    DragSteps SYNCHRONOUS = new DragSteps() {
        @Override
        public void submit(Runnable work, Runnable done) {
            work.run();
            done.run();
        }

        @Override
        public void finish() { }
    };
}
