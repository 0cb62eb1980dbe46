package org.facefit.ui.edit;

import java.awt.Component;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import javax.swing.JMenuItem;
import javax.swing.JPopupMenu;

/** The 3D view's context menu in Points mode: right-click on a point offers to delete it. */
final class PointPopup extends MouseAdapter {
    private final EditController controller;
    private final Component view;

    PointPopup(EditController controller, Component view) {
        this.controller = controller;
        this.view = view;
    }

    @Override public void mousePressed(MouseEvent e) { popup(e); }
    @Override public void mouseReleased(MouseEvent e) { popup(e); }

    private void popup(MouseEvent e) {
        if (!e.isPopupTrigger() || controller.mode() != EditMode.POINTS) return;
        int id = controller.meshPointAt(e.getX(), e.getY());
        if (id < 0) return;
        controller.select(id);
        JPopupMenu p = new JPopupMenu();
        JMenuItem del = new JMenuItem("Delete point " + id);
        del.addActionListener(a -> controller.deleteSelection());
        p.add(del);
        p.show(view, e.getX(), e.getY());
    }
}
