package org.facefit.ui.doc;

import java.awt.Window;
import java.awt.event.ActionEvent;
import javax.swing.AbstractAction;
import javax.swing.JComponent;
import javax.swing.JRootPane;
import javax.swing.KeyStroke;
import javax.swing.RootPaneContainer;

/** Escape closes a tool window (stepper, compare, messages, help, preferences), whatever in it has the focus. */
public final class EscapeCloses {
    static final String ACTION = "facefit.escapeCloses";

    private EscapeCloses() {
    }

    /** Binds Escape on {@code w}'s root pane to dispose {@code w}. */
    public static <W extends Window & RootPaneContainer> void install(W w) {
        install(w.getRootPane(), w::dispose);
    }

    /** Binds Escape on {@code root} (when its window has the focus) to {@code close}. */
    public static void install(JRootPane root, Runnable close) {
        root.getInputMap(JComponent.WHEN_IN_FOCUSED_WINDOW).put(KeyStroke.getKeyStroke("ESCAPE"), ACTION);
        root.getActionMap().put(ACTION, new AbstractAction() {
            @Override
            public void actionPerformed(ActionEvent e) {
                close.run();
            }
        });
    }
}
