package org.facefit.ui.edit;

import java.awt.event.KeyEvent;
import java.util.EnumMap;
import java.util.Map;
import java.util.function.Consumer;
import javax.swing.ButtonGroup;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.JRadioButtonMenuItem;
import javax.swing.KeyStroke;

/**
 * The main window's Mapping menu: the editor's modes (View, Points, Template) as radio items, enabled while a mapping
 * session is on, then Delete point and Snap to vertices. Event thread only.
 */
final class MappingMenu {
    private final JMenu menu = new JMenu("Mapping");
    private final Map<EditMode, JRadioButtonMenuItem> modeItems = new EnumMap<>(EditMode.class);

    /** {@code mode}: a mode chosen; {@code delete}: Delete point; {@code snap}: Snap to vertices switched on or off. */
    MappingMenu(Consumer<EditMode> mode, Runnable delete, Consumer<Boolean> snap) {
        ButtonGroup group = new ButtonGroup();
        for (EditMode m : EditMode.values()) {
            JRadioButtonMenuItem item = new JRadioButtonMenuItem(m.label());
            item.setEnabled(false);
            item.addActionListener(e -> mode.accept(m));
            group.add(item);
            menu.add(item);
            modeItems.put(m, item);
        }
        modeItems.get(EditMode.VIEW).setSelected(true);
        menu.addSeparator();
        JMenuItem del = new JMenuItem("Delete point");
        del.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, 0));
        del.addActionListener(e -> delete.run());
        menu.add(del);
        JCheckBoxMenuItem snapping = new JCheckBoxMenuItem("Snap to vertices");
        snapping.addActionListener(e -> snap.accept(snapping.isSelected()));
        menu.add(snapping);
    }

    JMenu menu() { return menu; }

    /** The modes can be chosen ({@code true}: a session is on) or not (View selected). */
    void enableModes(boolean on) {
        for (JRadioButtonMenuItem item : modeItems.values()) item.setEnabled(on);
        if (!on) modeItems.get(EditMode.VIEW).setSelected(true);
    }

    /** Shows {@code m} as the mode chosen. */
    void select(EditMode m) {
        modeItems.get(m).setSelected(true);
    }
}
