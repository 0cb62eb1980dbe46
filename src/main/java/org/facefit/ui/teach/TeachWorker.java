package org.facefit.ui.teach;

import java.io.IOException;
import java.util.function.Consumer;
import javax.swing.SwingWorker;
import org.facefit.project.Project;
import org.facefit.teach.TeachData;
import org.facefit.teach.TeachPipeline;

/**
 * Computes a project's teaching data ({@link TeachPipeline#compute}) off the event thread, on a copy
 * of the project so that edits made meanwhile do not race with it, then hands the data over on the
 * event thread. Shared by the teaching stepper and the compare window.
 */
public final class TeachWorker {
    private TeachWorker() {}

    /**
     * @param shown  event thread: the data (an exception it throws is reported through {@code failed})
     * @param failed event thread: a one-line reason when the project cannot be mapped
     */
    public static void compute(Project project, Consumer<TeachData> shown, Consumer<String> failed) {
        Project copy;
        try {
            copy = TeachPipeline.copyOf(project);
        } catch (IOException e) {
            copy = project;
        }
        Project input = copy;
        new SwingWorker<TeachData, Void>() {
            @Override protected TeachData doInBackground() throws Exception { return TeachPipeline.compute(input); }
            @Override protected void done() {
                try {
                    shown.accept(get());
                } catch (Exception e) {
                    Throwable c = e.getCause() != null ? e.getCause() : e;
                    failed.accept(String.valueOf(c.getMessage()));
                }
            }
        }.execute();
    }
}
