package org.facefit.ui.edit;

/** Runs slow mapping work (a re-precompute) and then {@code done} on the event thread. */
@FunctionalInterface
public interface Background {
    void run(Runnable work, Runnable done);

    /** Runs both at once on the calling thread (tests). */
    Background SYNCHRONOUS = (work, done) -> {
        work.run();
        done.run();
    };
}
