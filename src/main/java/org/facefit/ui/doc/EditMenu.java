package org.facefit.ui.doc;

import java.awt.Toolkit;
import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.InputMap;
import javax.swing.JComponent;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.KeyStroke;

/**
 * Edit: Undo (Ctrl+Z) and Redo (Ctrl+Shift+Z, also Ctrl+Y) of the {@link ProjectDocument}'s history.
 * The two actions enable, disable and rename themselves ("Undo move point") as the history changes.
 * Other helpers may add items below them through {@link #menu()}.
 */
public final class EditMenu {
    private final ProjectDocument doc;
    private final JMenu menu = new JMenu("Edit");
    private final Action undo;
    private final Action redo;

    public EditMenu(ProjectDocument doc) {
        this.doc = doc;
        int ctrl = Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx();
        undo = action("Undo", KeyStroke.getKeyStroke(KeyEvent.VK_Z, ctrl), doc::undo);
        redo = action("Redo", KeyStroke.getKeyStroke(KeyEvent.VK_Z, ctrl | InputEvent.SHIFT_DOWN_MASK), doc::redo);
        menu.setMnemonic(KeyEvent.VK_E);
        JMenuItem u = menu.add(undo);
        u.setName("edit.undo");
        JMenuItem r = menu.add(redo);
        r.setName("edit.redo");
        doc.addListener((d, c) -> update());
        update();
    }

    public JMenu menu() { return menu; }
    public Action undoAction() { return undo; }
    public Action redoAction() { return redo; }

    /** Binds the second redo key (Ctrl+Y) on a component of the window (the menu item shows one key only). */
    public void installExtraKeys(JComponent root) {
        int ctrl = Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx();
        InputMap im = root.getInputMap(JComponent.WHEN_IN_FOCUSED_WINDOW);
        im.put(KeyStroke.getKeyStroke(KeyEvent.VK_Y, ctrl), "facefit.redo");
        root.getActionMap().put("facefit.redo", redo);
    }

    /** Enables and names the actions after the document's history. */
    public void update() {
        undo.setEnabled(doc.canUndo());
        redo.setEnabled(doc.canRedo());
        undo.putValue(Action.NAME, doc.canUndo() ? doc.undoPresentationName() : "Undo");
        redo.putValue(Action.NAME, doc.canRedo() ? doc.redoPresentationName() : "Redo");
    }

    private static Action action(String name, KeyStroke key, Runnable run) {
        AbstractAction a = new AbstractAction(name) {
            @Override
            public void actionPerformed(ActionEvent e) {
                if (isEnabled()) run.run();
            }
        };
        a.putValue(Action.ACCELERATOR_KEY, key);
        return a;
    }
}
