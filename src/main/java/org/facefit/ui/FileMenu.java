package org.facefit.ui;

import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.swing.JFileChooser;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.KeyStroke;
import javax.swing.filechooser.FileNameExtensionFilter;

/** File: open a mesh or a texture, export, recent files, quit. */
final class FileMenu {
    private final MainWindow window;
    private final JMenu menu = new JMenu("File");
    private final JMenu recentMenu = new JMenu("Recent files");
    private Path lastFolder;

    FileMenu(MainWindow window) {
        this.window = window;
        menu.setMnemonic(KeyEvent.VK_F);
        window.documentWindow().addItemsTo(menu);
        menu.add(item("Open mesh…", KeyEvent.VK_O, InputEvent.CTRL_DOWN_MASK, this::chooseMesh));
        menu.add(item("Open texture…", KeyEvent.VK_O, InputEvent.CTRL_DOWN_MASK | InputEvent.SHIFT_DOWN_MASK, this::chooseTexture));
        menu.add(recentMenu);
        menu.addSeparator();
        menu.add(item("Export…", KeyEvent.VK_E, InputEvent.CTRL_DOWN_MASK, () -> new ExportDialog(window).show()));
        menu.addSeparator();
        menu.add(item("Quit", KeyEvent.VK_Q, InputEvent.CTRL_DOWN_MASK, window::requestClose));
        refreshRecent();
    }

    JMenu menu() { return menu; }

    private static JMenuItem item(String text, int key, int mods, Runnable action) {
        JMenuItem i = new JMenuItem(text);
        i.setAccelerator(KeyStroke.getKeyStroke(key, mods));
        i.addActionListener(e -> action.run());
        return i;
    }

    private void chooseMesh() {
        Path p = choose("Open mesh", new FileNameExtensionFilter("Meshes (.obj, .ply, .stl, .gltf, .glb)",
                "obj", "ply", "stl", "gltf", "glb"));
        if (p != null) window.openMesh(p);
    }

    private void chooseTexture() {
        Path p = choose("Open texture", new FileNameExtensionFilter("Images (.png, .jpg, .jpeg, .bmp)", "png", "jpg", "jpeg", "bmp"));
        if (p != null) window.openTexture(p);
    }

    private Path choose(String title, FileNameExtensionFilter filter) {
        JFileChooser fc = new JFileChooser(lastFolder != null ? lastFolder.toFile() : null);
        fc.setDialogTitle(title);
        fc.setFileFilter(filter);
        if (fc.showOpenDialog(window) != JFileChooser.APPROVE_OPTION) return null;
        Path p = fc.getSelectedFile().toPath();
        lastFolder = p.getParent();
        return p;
    }

    /** Rebuilds the Recent files submenu from the preferences. */
    void refreshRecent() {
        recentMenu.removeAll();
        List<Path> files = window.recent().list();
        for (Path p : files) {
            JMenuItem i = new JMenuItem(p.getFileName() + "  —  " + (p.getParent() == null ? "" : p.getParent()));
            i.setEnabled(Files.exists(p));
            i.addActionListener(e -> window.open(List.of(p)));
            recentMenu.add(i);
        }
        if (files.isEmpty()) {
            JMenuItem none = new JMenuItem("(none yet)");
            none.setEnabled(false);
            recentMenu.add(none);
        } else {
            recentMenu.addSeparator();
            JMenuItem clear = new JMenuItem("Clear list");
            clear.addActionListener(e -> {
                window.recent().clear();
                refreshRecent();
            });
            recentMenu.add(clear);
        }
    }
}
