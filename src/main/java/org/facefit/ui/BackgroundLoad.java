package org.facefit.ui;

import java.nio.file.Path;
import java.util.concurrent.ExecutionException;
import java.util.function.Consumer;
import javax.swing.SwingWorker;
import org.facefit.ui.doc.ProgressDialog;

/**
 * Reads one file off the event thread, with the status bar showing progress, and hands the result
 * back on the event thread; a failure becomes a one-line dialog naming the file. After a moment a
 * small window offers Cancel ({@link org.facefit.ui.doc.ProgressDialog}): the readers cannot be stopped
 * mid-file, so a cancelled read finishes in the background and its result is discarded.
 */
final class BackgroundLoad<T> extends SwingWorker<T, Void> {
    /** A reader that may fail with any exception. */
    interface Reader<T> {
        T read(Path file) throws Exception;
    }

    private final MainWindow window;
    private final Path file;
    private final Reader<T> reader;
    private final Consumer<T> done;
    private ProgressDialog progress;

    private BackgroundLoad(MainWindow window, Path file, Reader<T> reader, Consumer<T> done) {
        this.window = window;
        this.file = file;
        this.reader = reader;
        this.done = done;
    }

    static <T> BackgroundLoad<T> start(MainWindow window, Path file, Reader<T> reader, Consumer<T> done) {
        BackgroundLoad<T> w = new BackgroundLoad<>(window, file, reader, done);
        window.status().startBusy("Opening " + file.getFileName() + "…");
        w.progress = ProgressDialog.after(window, "Opening " + file.getFileName(), 700, () -> w.cancel(true));
        w.execute();
        return w;
    }

    @Override
    protected T doInBackground() throws Exception {
        return reader.read(file);
    }

    @Override
    protected void done() {
        window.status().endBusy();
        progress.close();
        if (isCancelled()) {
            window.status().message("Opening " + file.getFileName() + " cancelled; what was read is discarded");
            return;
        }
        try {
            T result = get();
            done.accept(result);
        } catch (ExecutionException e) {
            fail(e.getCause());
        } catch (RuntimeException e) {
            fail(e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** The one line the CLI would print, in a dialog; the status bar says the file was not opened. */
    private void fail(Throwable cause) {
        String msg = FileReaders.describe(file, cause);
        window.status().message("Could not open " + file.getFileName());
        window.showError("Could not open file", msg);
    }
}
