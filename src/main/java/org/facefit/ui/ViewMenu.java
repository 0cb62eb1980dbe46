package org.facefit.ui;

import java.awt.event.KeyEvent;
import java.util.EnumMap;
import java.util.Map;
import javax.swing.ButtonGroup;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.JRadioButtonMenuItem;
import javax.swing.KeyStroke;
import org.facefit.render.Camera;
import org.facefit.ui.view.ViewMode;

/**
 * View: drawing mode (S shaded, T textured, W wireframe), the wireframe overlay, camera presets
 * (1 front, 2 left side, 3 three-quarter, 4 back, 5 right side, 6 top), O orthographic / perspective,
 * F fit, reset (these act on the view shown: the mapping workbench's or Craft mode's), and the
 * light/dark theme. The single-key
 * accelerators work whenever the window has the focus. Messages… lists the warnings of the last mesh
 * read ({@link MessagesWindow}).
 */
final class ViewMenu {
    private final MainWindow window;
    private final JMenu menu = new JMenu("View");
    private final Map<ViewMode, JRadioButtonMenuItem> modes = new EnumMap<>(ViewMode.class);
    private final Map<Theme, JRadioButtonMenuItem> themes = new EnumMap<>(Theme.class);
    private final JCheckBoxMenuItem overlay = new JCheckBoxMenuItem("Wireframe overlay");
    private final JCheckBoxMenuItem ortho = new JCheckBoxMenuItem("Orthographic");

    ViewMenu(MainWindow window) {
        this.window = window;
        menu.setMnemonic(KeyEvent.VK_V);
        ButtonGroup g = new ButtonGroup();
        int[] keys = {KeyEvent.VK_S, KeyEvent.VK_T, KeyEvent.VK_W};
        for (ViewMode m : ViewMode.values()) {
            JRadioButtonMenuItem i = new JRadioButtonMenuItem(m.label(), m == window.view().mode());
            i.setAccelerator(KeyStroke.getKeyStroke(keys[m.ordinal()], 0));
            i.addActionListener(e -> window.setMode(m));
            g.add(i);
            modes.put(m, i);
            menu.add(i);
        }
        overlay.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_E, 0));
        overlay.addActionListener(e -> window.view().setEdgeOverlay(overlay.isSelected()));
        menu.add(overlay);
        menu.addSeparator();
        menu.add(camera("Front", KeyEvent.VK_1, () -> window.cameraView().preset(Camera.Preset.FRONT)));
        menu.add(camera("Side", KeyEvent.VK_2, () -> window.cameraView().preset(Camera.Preset.LEFT_SIDE)));
        menu.add(camera("Three-quarter", KeyEvent.VK_3, () -> window.cameraView().preset(Camera.Preset.THREE_QUARTER)));
        menu.add(camera("Back", KeyEvent.VK_4, () -> window.cameraView().preset(Camera.Preset.BACK)));
        menu.add(camera("Right side", KeyEvent.VK_5, () -> window.cameraView().preset(Camera.Preset.RIGHT_SIDE)));
        menu.add(camera("Top", KeyEvent.VK_6, () -> window.cameraView().preset(Camera.Preset.TOP)));
        ortho.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_O, 0));
        ortho.setName("view.orthographic");
        ortho.addActionListener(e -> window.cameraView().setOrthographic(ortho.isSelected()));
        menu.add(ortho);
        menu.add(camera("Fit to view", KeyEvent.VK_F, () -> window.cameraView().refit()));
        menu.add(camera("Reset camera", KeyEvent.VK_R, () -> window.cameraView().fit()));
        menu.addSeparator();
        JMenuItem messages = new JMenuItem("Messages…");
        messages.setName("view.messages");
        messages.addActionListener(e -> window.showMessages());
        menu.add(messages);
        menu.addSeparator();
        ButtonGroup tg = new ButtonGroup();
        for (Theme t : Theme.values()) {
            JRadioButtonMenuItem i = new JRadioButtonMenuItem(t == Theme.LIGHT ? "Light theme" : "Dark theme", t == window.theme());
            i.addActionListener(e -> window.setTheme(t));
            tg.add(i);
            themes.put(t, i);
            menu.add(i);
        }
    }

    private JMenuItem camera(String text, int key, Runnable change) {
        JMenuItem i = new JMenuItem(text);
        i.setAccelerator(KeyStroke.getKeyStroke(key, 0));
        i.addActionListener(e -> change.run());
        return i;
    }

    JMenu menu() { return menu; }

    void selectMode(ViewMode m) { modes.get(m).setSelected(true); }
    void selectTheme(Theme t) { themes.get(t).setSelected(true); }

    /** The menu item of a mode, a preset or a toggle, by its text (for tests and the help page). */
    JMenuItem item(String text) {
        for (int i = 0; i < menu.getItemCount(); i++) {
            JMenuItem it = menu.getItem(i);
            if (it != null && it.getText().equals(text)) return it;
        }
        throw new IllegalArgumentException("no View menu item '" + text + "'");
    }
}
