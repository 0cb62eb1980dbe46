package org.facefit.ui;

import java.awt.event.KeyEvent;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.KeyStroke;

/** Help: the keyboard and mouse controls, and About FaceFit. */
final class HelpMenu {
    private final JMenu menu = new JMenu("Help");

    HelpMenu(MainWindow window) {
        menu.setMnemonic(KeyEvent.VK_H);
        JMenuItem controls = new JMenuItem("Keyboard and mouse controls");
        controls.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_F1, 0));
        controls.addActionListener(e -> ControlsDialog.show(window));
        menu.add(controls);
        JMenuItem about = new JMenuItem("About FaceFit");
        about.addActionListener(e -> AboutDialog.show(window));
        menu.add(about);
    }

    JMenu menu() { return menu; }
}
