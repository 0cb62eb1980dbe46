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
import org.facefit.ui.doc.ProjectFolder;

/**
 * File: Open… (Ctrl+O: a project, mesh or photo by the file's type), the project items, Open mesh…,
 * Open photo…, recent files, export, preferences, quit. Every dialog opens in the project's folder
 * ({@link ProjectFolder}).
 */
final class FileMenu {
    private final MainWindow window;
    private final JMenu menu = new JMenu("File");
    private final JMenu recentMenu = new JMenu("Recent files");
    private static final FileNameExtensionFilter MESHES = new FileNameExtensionFilter("Meshes (.obj, .ply, .stl, .gltf, .glb)",
            "obj", "ply", "stl", "gltf", "glb");
    private static final FileNameExtensionFilter PHOTOS = new FileNameExtensionFilter("Photos (.png, .jpg, .jpeg, .bmp)",
            "png", "jpg", "jpeg", "bmp");
    private Path lastFolder;

    FileMenu(MainWindow window) {
        this.window = window;
        menu.setMnemonic(KeyEvent.VK_F);
        JMenuItem any = item("Open…", KeyEvent.VK_O, InputEvent.CTRL_DOWN_MASK, this::chooseAny);
        any.setName("file.open");
        menu.add(any);
        window.documentWindow().addItemsTo(menu);
        JMenuItem mesh = new JMenuItem("Open mesh…");
        mesh.setName("file.openMesh");
        mesh.addActionListener(e -> chooseMesh());
        menu.add(mesh);
        JMenuItem photo = item("Open photo…", KeyEvent.VK_O, InputEvent.CTRL_DOWN_MASK | InputEvent.SHIFT_DOWN_MASK, this::chooseTexture);
        photo.setName("file.openPhoto");
        menu.add(photo);
        menu.add(recentMenu);
        menu.addSeparator();
        JMenuItem export = item("Export…", KeyEvent.VK_E, InputEvent.CTRL_DOWN_MASK, () -> new ExportDialog(window).show());
        export.setName("file.export");
        menu.add(export);
        JMenuItem prefs = new JMenuItem("Preferences…");
        prefs.setName("file.preferences");
        prefs.addActionListener(e -> PreferencesDialog.show(window));
        menu.add(prefs);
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

    private void chooseAny() {
        FileNameExtensionFilter all = new FileNameExtensionFilter("Projects, meshes and photos",
                "json", "obj", "ply", "stl", "gltf", "glb", "png", "jpg", "jpeg", "bmp");
        JFileChooser fc = chooser("Open a project, mesh or photo");
        fc.addChoosableFileFilter(all);
        fc.addChoosableFileFilter(new FileNameExtensionFilter("Projects (.facefit.json)", "json"));
        fc.addChoosableFileFilter(MESHES);
        fc.addChoosableFileFilter(PHOTOS);
        fc.setFileFilter(all);
        Path p = show(fc);
        if (p != null) window.open(List.of(p));
    }

    private void chooseMesh() {
        Path p = choose("Open mesh", MESHES);
        if (p != null) window.openMesh(p);
    }

    private void chooseTexture() {
        Path p = choose("Open photo", PHOTOS);
        if (p != null) window.openTexture(p);
    }

    private Path choose(String title, FileNameExtensionFilter filter) {
        JFileChooser fc = chooser(title);
        fc.setFileFilter(filter);
        return show(fc);
    }

    /** A chooser in the project's folder (or the last one used while the project is untitled). */
    private JFileChooser chooser(String title) {
        JFileChooser fc = new JFileChooser(ProjectFolder.of(window.document(), lastFolder).toFile());
        fc.setDialogTitle(title);
        return fc;
    }

    private Path show(JFileChooser fc) {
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
