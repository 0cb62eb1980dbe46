package org.facefit.ui.edit;

import javax.swing.SwingWorker;

/** {@link Background} on a {@link SwingWorker}: the work off the event thread, {@code done} back on it. */
final class SwingBackground implements Background {
    @Override
    public void run(Runnable work, Runnable done) {
        new SwingWorker<Void, Void>() {
            @Override
            protected Void doInBackground() {
                work.run();
                return null;
            }

            @Override
            protected void done() {
                done.run();
            }
        }.execute();
    }
}
