package org.facefit.teach;

import java.io.IOException;
import java.util.concurrent.Executor;
import java.util.function.Consumer;

import org.facefit.project.Project;

/**
 * Computes a project's teaching data ({@link TeachPipeline#compute(Project)}) on a background
 * thread, on a copy of the project taken on the caller's thread so that edits made meanwhile do not
 * race with it, then hands the data over through the caller's executor (the event thread for the
 * desktop application: {@code EventQueue::invokeLater}). Shared by the teaching stepper and the
 * compare window.
 */
public final class TeachJob {
    private TeachJob() {}

    /**
     * @param deliver runs the callbacks (the thread that shows the data)
     * @param shown   the data (an exception it throws is reported through {@code failed})
     * @param failed  a one-line reason when the project cannot be mapped
     */
    public static void start(Project project, Executor deliver, Consumer<TeachData> shown, Consumer<String> failed) {
        Project copy;
        try {
            copy = TeachPipeline.copyOf(project);
        } catch (IOException e) {
            copy = project;
        }
        Project input = copy;
        Thread worker = new Thread(() -> {
            TeachData data;
            try {
                data = TeachPipeline.compute(input);
            } catch (Exception | Error e) {
                deliver.execute(() -> failed.accept(String.valueOf(e.getMessage())));
                return;
            }
            deliver.execute(() -> {
                try {
                    shown.accept(data);
                } catch (RuntimeException e) {
                    Throwable c = e.getCause() != null ? e.getCause() : e;
                    failed.accept(String.valueOf(c.getMessage()));
                }
            });
        }, "teach-data");
        worker.setDaemon(true);
        worker.start();
    }
}
