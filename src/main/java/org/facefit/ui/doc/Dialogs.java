package org.facefit.ui.doc;

import java.awt.Component;

/**
 * The questions and error messages the application puts to the user, behind one service: the app
 * answers them with Swing dialogs ({@link #swing()}), tests with {@link #headless()}, which shows
 * nothing and answers at once. The application installs its service at start-up
 * ({@code FaceFitApp.launch}); a test installs the headless one with {@link #use} before it opens a
 * window — the one hook. Until {@link #use} is called the Swing service answers.
 */
public interface Dialogs {
    /**
     * Shows an error message that the user acknowledges.
     *
     * @return whether it was shown; when not, the caller reports the message another way (the
     *         status bar, standard error)
     */
    boolean error(Component owner, String title, String message);

    /**
     * Asks the user to pick one of {@code options}.
     *
     * @param message     a string, a component, or an array of them (as {@code JOptionPane} takes)
     * @param initial     the index of the option selected at first
     * @param messageType a {@code JOptionPane} message type (its icon)
     * @return the index picked, or −1 when the question was closed without an answer
     */
    int choose(Component owner, String title, Object message, Object[] options, int initial, int messageType);

    /** Asks OK / Cancel before a destructive action; true to go on. */
    boolean confirm(Component owner, String title, String message);

    /** Swing option panes (errors are not shown on a headless JVM). */
    static Dialogs swing() { return SwingDialogs.INSTANCE; }

    /**
     * No dialogs: errors are not shown (false, so they go to the status bar or standard error),
     * every choice is closed without an answer (each prompt's cancel: keep the unsaved project open,
     * recover later, keep the points), every confirmation goes on.
     */
    static Dialogs headless() { return HeadlessDialogs.INSTANCE; }

    /** The service in use. */
    static Dialogs current() { return InstalledDialogs.current; }

    /** Installs the service that answers from now on (the application's start-up, or a test). */
    static void use(Dialogs dialogs) {
        if (dialogs == null) throw new IllegalArgumentException("dialogs must not be null");
        InstalledDialogs.current = dialogs;
    }
}
