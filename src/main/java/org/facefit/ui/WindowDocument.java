package org.facefit.ui;

import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.awt.image.BufferedImage;
import java.io.InputStream;
import java.nio.file.Path;
import java.util.concurrent.CompletableFuture;
import javax.swing.JFrame;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.facefit.project.Project;
import org.facefit.ui.doc.DocumentFiles;
import org.facefit.ui.doc.LongTask;
import org.facefit.ui.doc.ProjectDocument;

/**
 * Connects the window to its {@link ProjectDocument}: the project items of the File menu, the
 * unsaved-changes prompt on close, autosave and crash recovery ({@link DocumentFiles}), and showing
 * a project's mesh and texture. Kept apart from {@link MainWindow} so that class stays small.
 */
final class WindowDocument implements DocumentFiles.Host, org.facefit.ui.scan.ScanMenu.Host {
    private final MainWindow window;
    private final DocumentFiles files;

    WindowDocument(MainWindow window, ProjectDocument doc) {
        this.window = window;
        this.files = new DocumentFiles(window, doc, this).start();
        window.setDefaultCloseOperation(JFrame.DO_NOTHING_ON_CLOSE);
        window.addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                org.facefit.ui.view.StartupTiming.mark("quit requested");
                org.facefit.ui.edit.EditTools.stopWarmup();
                if (files.requestClose()) window.dispose();
            }

            @Override
            public void windowClosed(WindowEvent e) {
                // Closed without the prompt (dispose() from code): keep unsaved work in the recovery
                // copy, and stop the timers so they do not keep the application alive.
                files.autosave().saveNow();
                files.autosave().flush(); // the JVM exits right after the window closed
                files.autosave().stop();
            }
        });
        doc.addListener((d, c) -> window.updateTitle());
        // The document starts as the embedded default project (what the window shows at start),
        // read off the event thread; skipped if the user opened or edited something first.
        CompletableFuture.supplyAsync(Project::defaultProject).thenAccept(p -> SwingUtilities.invokeLater(() -> {
            if (doc.revision() == 0 && doc.isUntitled()) doc.replace(p, null, false);
        }));
    }

    DocumentFiles files() { return files; }

    @Override
    public ProjectDocument document() { return files.document(); }

    /** New project, Open project…, Save, Save As… at the top of the File menu. */
    void addItemsTo(JMenu menu) {
        int ctrl = InputEvent.CTRL_DOWN_MASK;
        menu.add(item("New project", KeyEvent.VK_N, ctrl, files::newProject, "file.newProject"));
        int shift = InputEvent.SHIFT_DOWN_MASK;
        menu.add(item("New from photo…", KeyEvent.VK_N, ctrl | shift, this::chooseNewFromPhoto, "file.newFromPhoto"));
        menu.add(item("Open project…", KeyEvent.VK_O, ctrl | InputEvent.ALT_DOWN_MASK, files::openChosen, "file.openProject"));
        menu.add(item("Save", KeyEvent.VK_S, ctrl, files::save, "file.save"));
        menu.add(item("Save As…", KeyEvent.VK_S, ctrl | InputEvent.SHIFT_DOWN_MASK, files::saveAs, "file.saveAs"));
        menu.addSeparator();
    }

    private void chooseNewFromPhoto() {
        javax.swing.JFileChooser fc = new javax.swing.JFileChooser();
        fc.setDialogTitle("New from photo");
        fc.setFileFilter(new javax.swing.filechooser.FileNameExtensionFilter("Images (.png, .jpg, .jpeg, .bmp)",
                "png", "jpg", "jpeg", "bmp"));
        if (fc.showOpenDialog(window) == javax.swing.JFileChooser.APPROVE_OPTION) {
            files.newFromPhoto(fc.getSelectedFile().toPath());
        }
    }

    private static JMenuItem item(String text, int key, int mods, Runnable action, String name) {
        JMenuItem i = new JMenuItem(text);
        i.setName(name);
        i.setAccelerator(KeyStroke.getKeyStroke(key, mods));
        i.addActionListener(e -> action.run());
        return i;
    }

    @Override
    public void showProject(Project p) {
        Path mesh = p.resolve(p.meshSource());
        if (mesh != null) window.loadMesh(mesh);
        else LongTask.of(window, "Loading the generic head", pr -> EmbeddedData.genericHead())
                .onSuccess(m -> window.showMesh(m, "generic head (MakeHuman hm08)")).start();
        Path tex = p.resolve(p.textureSource());
        if (tex != null) window.loadTexture(tex);
        else LongTask.of(window, "Loading the portrait", pr -> {
            try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
                return ImageFiles.toBufferedImage(ImageFiles.read(in, "embedded photo"));
            }
        }).onSuccess((BufferedImage img) -> window.showTexture(img, "astronaut_eileen_collins_nasa_pd.png")).start();
    }

    @Override
    public void pointsSuggested(Project p) { window.suggestPoints().markAll(p); }

    @Override
    public void rememberRecent(Path projectFile) {
        window.recent().add(projectFile);
        window.fileMenu().refreshRecent();
    }

    @Override
    public void status(String message) {
        window.status().message(message);
    }

    @Override
    public void replacePoints(String why) {
        window.editTools().workspace().setPointSet(true);
        window.status().message(why + " — the Point set tool is on: drag the L, R, M anchors onto the eyes and mouth of the new texture");
    }

    @Override
    public void error(String title, String message) {
        window.status().message(message);
        window.showError(title, message);
    }
}
