package org.facefit.ui.doc;

import java.awt.Component;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.NoSuchFileException;
import javax.swing.JOptionPane;

/** One clear line for a failure, never a stack trace; and how the app shows it. */
public final class Errors {
    private Errors() {
    }

    /**
     * The failure as one line. Project, mesh and scanner exceptions already name file + line/column
     * or JSON path; file-system errors get the file named; anything else its message (or its kind).
     */
    public static String describe(Throwable t) {
        while ((t instanceof java.util.concurrent.ExecutionException || t instanceof java.lang.reflect.InvocationTargetException
                || t instanceof java.io.UncheckedIOException || t instanceof java.util.concurrent.CompletionException) && t.getCause() != null) {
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

    /** An error dialog, or a line on stderr under {@code -Dfacefit.noDialogs=true} (tests). */
    public static void show(Component owner, String title, String message) {
        if (Boolean.getBoolean("facefit.noDialogs") || java.awt.GraphicsEnvironment.isHeadless()) {
            System.err.println("facefit: " + title + ": " + message);
            return;
        }
        JOptionPane.showMessageDialog(owner, message, title, JOptionPane.ERROR_MESSAGE);
    }
}
