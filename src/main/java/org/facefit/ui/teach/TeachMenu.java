package org.facefit.ui.teach;

import java.awt.Toolkit;
import java.awt.Window;
import java.awt.event.KeyEvent;
import java.util.function.Supplier;

import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.KeyStroke;

import org.facefit.mapping.MappingSession;
import org.facefit.project.Project;
import org.facefit.ui.compare.CompareWindow;
import org.facefit.ui.edit.EditTools;
import org.facefit.ui.teach.space.FaceSpaceDialog;

/**
 * The "Teach" menu: the teaching stepper (Ctrl+Shift+T) and Compare without/with templates
 * (Ctrl+Shift+C), both on the project the supplier returns (the main window's current project), and
 * the face-space lesson (Ctrl+Shift+F) on the default face space.
 */
public final class TeachMenu {
    private final JMenu menu = new JMenu("Teach");

    public TeachMenu(Window owner, Supplier<Project> project) {
        this(owner, project, () -> null);
    }

    /**
     * @param live the editor's mapping session, or null while there is none: Compare then follows it
     */
    public TeachMenu(Window owner, Supplier<Project> project, Supplier<MappingSession> live) {
        menu.setMnemonic(KeyEvent.VK_T);
        int ctrl = Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx() | KeyEvent.SHIFT_DOWN_MASK;
        JMenuItem stepper = new JMenuItem("Teaching stepper…");
        stepper.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_T, ctrl));
        stepper.addActionListener(e -> TeachDialog.open(owner, project.get()));
        JMenuItem compare = new JMenuItem("Compare without / with templates…");
        compare.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_C, ctrl));
        compare.addActionListener(e -> CompareWindow.open(owner, project.get(), live.get()));
        JMenuItem space = new JMenuItem("Face-space lesson…");
        space.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_F, ctrl));
        space.addActionListener(e -> FaceSpaceDialog.open(owner));
        menu.add(stepper);
        menu.add(compare);
        menu.addSeparator();
        menu.add(space);
    }

    public JMenu menu() { return menu; }

    /** The editor's session once it has started, else null (for the main window's menu line). */
    public static MappingSession liveSession(EditTools tools) {
        if (tools == null || tools.starting() == null || !tools.starting().isDone() || tools.starting().isCancelled()) return null;
        try {
            return tools.starting().get().session();
        } catch (Exception e) {
            return null;
        }
    }
}
