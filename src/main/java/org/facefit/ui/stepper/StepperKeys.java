package org.facefit.ui.stepper;

import java.awt.event.ActionEvent;
import javax.swing.AbstractAction;
import javax.swing.JComponent;
import javax.swing.JRootPane;
import javax.swing.KeyStroke;

/**
 * The keys of a teaching stepper window: ← ↑ Page Up go back a stage, → ↓ Page Down go on, Home and
 * End jump to the first and last stage, Escape closes. They are bound on the window (so they work from
 * the moment it opens, whatever has the focus) and on the picture itself, because a split pane around
 * the picture takes the arrow keys to move its divider before the window sees them.
 */
public final class StepperKeys {
    /** What the keys do. */
    public record Actions(Runnable previous, Runnable next, Runnable first, Runnable last, Runnable close) {
    }

    private StepperKeys() {
    }

    /** Binds the stepper keys on {@code root} (whole window) and on {@code picture} (when it has the focus). */
    public static void install(JRootPane root, JComponent picture, Actions a) {
        for (String k : new String[] {"LEFT", "UP", "PAGE_UP"}) bind(root, picture, k, a.previous());
        for (String k : new String[] {"RIGHT", "DOWN", "PAGE_DOWN"}) bind(root, picture, k, a.next());
        bind(root, picture, "HOME", a.first());
        bind(root, picture, "END", a.last());
        bind(root, picture, "ESCAPE", a.close());
    }

    private static void bind(JRootPane root, JComponent picture, String key, Runnable r) {
        AbstractAction action = new AbstractAction() {
            @Override
            public void actionPerformed(ActionEvent e) {
                r.run();
            }
        };
        root.getInputMap(JComponent.WHEN_IN_FOCUSED_WINDOW).put(KeyStroke.getKeyStroke(key), key);
        root.getActionMap().put(key, action);
        picture.getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(key), key);
        picture.getActionMap().put(key, action);
    }
}
