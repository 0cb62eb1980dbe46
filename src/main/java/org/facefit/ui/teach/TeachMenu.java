package org.facefit.ui.teach;

import java.awt.Toolkit;
import java.awt.Window;
import java.awt.event.KeyEvent;
import java.util.function.Supplier;

import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.KeyStroke;

import org.facefit.project.Project;
import org.facefit.ui.compare.CompareWindow;

/**
 * The "Teach" menu: the teaching stepper (Ctrl+Shift+T) and Compare without/with templates
 * (Ctrl+Shift+C), both on the project the supplier returns (the main window's current project).
 */
public final class TeachMenu {
    private final JMenu menu = new JMenu("Teach");

    public TeachMenu(Window owner, Supplier<Project> project) {
        menu.setMnemonic(KeyEvent.VK_T);
        int ctrl = Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx() | KeyEvent.SHIFT_DOWN_MASK;
        JMenuItem stepper = new JMenuItem("Teaching stepper…");
        stepper.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_T, ctrl));
        stepper.addActionListener(e -> TeachDialog.open(owner, project.get()));
        JMenuItem compare = new JMenuItem("Compare without / with templates…");
        compare.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_C, ctrl));
        compare.addActionListener(e -> CompareWindow.open(owner, project.get()));
        menu.add(stepper);
        menu.add(compare);
    }

    public JMenu menu() { return menu; }
}
