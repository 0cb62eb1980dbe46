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
import javax.swing.undo.UndoableEdit;
import java.util.function.Consumer;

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
    private Consumer<String> reporter = s -> { };

    public EditMenu(ProjectDocument doc) {
        this.doc = doc;
        int ctrl = Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx();
        undo = action("Undo", KeyStroke.getKeyStroke(KeyEvent.VK_Z, ctrl), () -> step(true));
        redo = action("Redo", KeyStroke.getKeyStroke(KeyEvent.VK_Z, ctrl | InputEvent.SHIFT_DOWN_MASK), () -> step(false));
        menu.setMnemonic(KeyEvent.VK_E);
        JMenuItem u = menu.add(undo);
        u.setName("edit.undo");
        JMenuItem r = menu.add(redo);
        r.setName("edit.redo");
        doc.addListener((d, c) -> update());
        update();
    }

    /** Where the line saying what an undo or redo did goes (the status bar). */
    public void onReport(Consumer<String> r) { reporter = r == null ? s -> { } : r; }

    /**
     * Undoes or redoes one step and reports it: the edit's own line ({@link ReportedEdit}) or "Undone: name" /
     * "Redone: name"; a step that cannot run now (the mapping is being rebuilt) is reported too.
     */
    public void step(boolean back) {
        UndoableEdit e = back ? doc.editToUndo() : doc.editToRedo();
        if (e == null) {
            reporter.accept(back ? "Nothing to undo" : "Nothing to redo");
            return;
        }
        long revision = doc.revision();
        if (back) doc.undo();
        else doc.redo();
        if (doc.revision() == revision) {
            reporter.accept("Cannot " + (back ? "undo " : "redo ") + e.getPresentationName() + " yet: the mapping is being prepared");
            return;
        }
        if (e instanceof ReportedEdit r) reporter.accept(back ? r.afterUndo() : r.afterRedo());
        else reporter.accept((back ? "Undone: " : "Redone: ") + e.getPresentationName());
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
