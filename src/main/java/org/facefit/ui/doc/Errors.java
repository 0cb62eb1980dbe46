package org.facefit.ui.doc;

import java.awt.Component;
import java.io.UncheckedIOException;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.NoSuchFileException;
import java.util.concurrent.CompletionException;
import java.util.concurrent.ExecutionException;

/** One clear line for a failure, never a stack trace; and how the app shows it. */
public final class Errors {
    private Errors() {
    }

    /**
     * The failure as one line. Project, mesh and scanner exceptions already name file + line/column
     * or JSON path; file-system errors get the file named; anything else its message (or its kind).
     */
    public static String describe(Throwable t) {
        while ((t instanceof ExecutionException || t instanceof InvocationTargetException
                || t instanceof UncheckedIOException || t instanceof CompletionException) && t.getCause() != null) {
            t = t.getCause();
        }
        if (t instanceof NoSuchFileException e) return e.getFile() + ": no such file";
        if (t instanceof AccessDeniedException e) return e.getFile() + ": permission denied";
        if (t instanceof FileSystemException e) {
            return e.getFile() + ": " + (e.getReason() != null ? e.getReason() : e.getClass().getSimpleName());
        }
        if (t instanceof OutOfMemoryError) return "not enough memory (start FaceFit with a larger -Xmx)";
        String m = t.getMessage();
        if (m == null || m.isBlank()) return t.getClass().getSimpleName();
        int nl = m.indexOf('\n');
        return nl < 0 ? m : m.substring(0, nl);
    }

    /** An error dialog ({@link Dialogs#error}), or a line on stderr where the dialog service shows none. */
    public static void show(Component owner, String title, String message) {
        if (!Dialogs.current().error(owner, title, message)) System.err.println("facefit: " + title + ": " + message);
    }
}
