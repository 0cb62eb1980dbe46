package org.facefit.ui.doc;

import java.awt.Component;
import java.awt.GraphicsEnvironment;
import javax.swing.JOptionPane;

/** {@link Dialogs} as Swing option panes: the application's. */
final class SwingDialogs implements Dialogs {
    static final SwingDialogs INSTANCE = new SwingDialogs();

    private SwingDialogs() {
    }

    @Override
    public boolean error(Component owner, String title, String message) {
        if (GraphicsEnvironment.isHeadless()) return false;
        JOptionPane.showMessageDialog(owner, message, title, JOptionPane.ERROR_MESSAGE);
        return true;
    }

    @Override
    public int choose(Component owner, String title, Object message, Object[] options, int initial, int messageType) {
        return JOptionPane.showOptionDialog(owner, message, title, JOptionPane.DEFAULT_OPTION, messageType, null,
                options, options[initial]);
    }

    @Override
    public boolean confirm(Component owner, String title, String message) {
        int r = JOptionPane.showConfirmDialog(owner, message, title, JOptionPane.OK_CANCEL_OPTION, JOptionPane.WARNING_MESSAGE);
        return r == JOptionPane.OK_OPTION;
    }
}
