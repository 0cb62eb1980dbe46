package org.facefit.ui;

import java.awt.Component;
import java.awt.Container;
import javax.swing.AbstractButton;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JFileChooser;
import javax.swing.JOptionPane;
import javax.swing.filechooser.FileFilter;

/**
 * Tooltips for the controls that Swing builds itself: the buttons of an option pane and the combo boxes
 * of a file chooser (its own buttons come with the look and feel's tooltips). Event thread only.
 */
final class ToolTips {
    private ToolTips() {
    }

    /** Every button of {@code pane} without a tooltip gets {@code tip}. */
    static void forOptionButtons(JOptionPane pane, String tip) {
        each(pane, AbstractButton.class, b -> b.setToolTipText(tip));
    }

    /**
     * The chooser's combo boxes: the one listing file filters says what the format decides, the other is
     * the folder list.
     */
    static void forChooser(JFileChooser chooser, String formatTip, String folderTip) {
        each(chooser, JComboBox.class, box -> {
            boolean filters = box.getItemCount() > 0 && box.getItemAt(0) instanceof FileFilter;
            box.setToolTipText(filters ? formatTip : folderTip);
        });
    }

    private static <T extends JComponent> void each(Container c, Class<T> type, java.util.function.Consumer<T> set) {
        for (Component child : c.getComponents()) {
            if (type.isInstance(child) && ((JComponent) child).getToolTipText() == null) set.accept(type.cast(child));
            if (child instanceof Container k) each(k, type, set);
        }
    }
}
