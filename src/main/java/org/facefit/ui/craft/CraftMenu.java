package org.facefit.ui.craft;

import java.awt.event.KeyEvent;
import java.util.EnumMap;
import java.util.Map;
import java.util.function.Consumer;
import javax.swing.Action;
import javax.swing.ButtonGroup;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.JRadioButtonMenuItem;
import org.facefit.craft.PullMode;

/**
 * The Craft menu: enter or leave Craft mode, the pull mode, undo/redo of pulls, reset to the standard
 * face and export. Other Craft tools join it with {@link #add}.
 */
public final class CraftMenu {
    private final JMenu menu = new JMenu("Craft");
    private final JCheckBoxMenuItem active = new JCheckBoxMenuItem("Craft mode");
    private final Map<PullMode, JRadioButtonMenuItem> modes = new EnumMap<>(PullMode.class);

    CraftMenu(Consumer<Boolean> activate, Consumer<PullMode> modeChosen, Action undo, Action redo, Action reset, Action export) {
        menu.setMnemonic(KeyEvent.VK_C);
        active.setName("craft.active");
        active.setToolTipText("Craft a face by pulling the standard face's contour curves (Shift: pull any point)");
        active.addActionListener(e -> activate.accept(active.isSelected()));
        menu.add(active);
        menu.addSeparator();
        ButtonGroup g = new ButtonGroup();
        for (PullMode m : new PullMode[] {PullMode.WORKING_REGION, PullMode.REGIONAL, PullMode.GLOBAL, PullMode.NONE}) {
            JRadioButtonMenuItem i = new JRadioButtonMenuItem("Mode: " + label(m), m == PullMode.GLOBAL);
            i.setName("craft.mode." + m.id());
            i.addActionListener(e -> modeChosen.accept(m));
            g.add(i);
            modes.put(m, i);
            menu.add(i);
        }
        menu.addSeparator();
        menu.add(undo).setName("craft.menu.undo");
        menu.add(redo).setName("craft.menu.redo");
        menu.add(reset).setName("craft.menu.reset");
        menu.add(export).setName("craft.menu.export");
    }

    /** The mode as the menu and the chooser name it. */
    static String label(PullMode m) {
        return switch (m) {
            case WORKING_REGION -> "Working region";
            case REGIONAL -> "Regional";
            case GLOBAL -> "Global";
            case NONE -> "None (Laplacian only)";
        };
    }

    public JMenu menu() { return menu; }

    /** Appends an item (another Craft tool). */
    public void add(JMenuItem item) { menu.add(item); }

    void selectMode(PullMode m) { modes.get(m).setSelected(true); }

    void showActive(boolean on) { active.setSelected(on); }
}
