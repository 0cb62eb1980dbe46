package org.facefit.ui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.GraphicsConfiguration;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import javax.swing.JFrame;
import javax.swing.JMenuBar;
import javax.swing.JPanel;
import javax.swing.SwingUtilities;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshReadResult;
import org.facefit.ui.doc.Dialogs;
import java.awt.Insets;
import java.awt.event.WindowEvent;
import org.facefit.project.Project;
import org.facefit.ui.doc.DocumentFiles;
import org.facefit.ui.doc.EditMenu;
import org.facefit.ui.doc.ProjectDocument;
import org.facefit.ui.craft.CraftMode;
import org.facefit.ui.edit.EditTools;
import org.facefit.ui.paint.HeadView;
import org.facefit.ui.paint.MainHeadView;
import org.facefit.ui.paint.PaintMenu;
import org.facefit.ui.scan.ScanMenu;
import org.facefit.ui.teach.TeachMenu;
import org.facefit.ui.view.GLView;
import org.facefit.ui.view.ViewMode;

/**
 * FaceFit's main window: the 3D view ({@link GLView}), the editor's side panel, the status bar and
 * the menus File, Edit (undo/redo), Scan, View, Teach and Help, with Mapping added by the editor
 * ({@link EditTools}) and Craft by {@link CraftMode} (a tool bar switches the mapping workbench and Craft mode). It holds what is shown (a mesh and a texture, each with its name); reading
 * files goes through {@link BackgroundLoad}. Event thread only.
 */
public final class MainWindow extends JFrame {
    private final GLView view = new GLView();
    private final StatusBar status = new StatusBar();
    private final RecentFiles recent = new RecentFiles(Theme.prefs());
    private final FileMenu fileMenu;
    /** The open project; one per window, its content replaced by New/Open/Restore. */
    private final ProjectDocument document = new ProjectDocument(Project.empty());
    private final EditMenu editMenu = new EditMenu(document);
    private final SuggestPoints suggestPoints = new SuggestPoints(this);
    private final WindowDocument documentWindow;
    private final ViewMenu viewMenu;
    private final PaintMenu paintMenu;
    private final MainHeadView headView;
    private final EditTools editTools;
    private final CraftMode craftMode;
    private final SourceChanges sources = new SourceChanges(this);
    /** Made when first shown (a dialog with its native window is not part of the first frame). */
    private MessagesWindow messages;
    /** The warnings of the last mesh read, and its file name (for the messages window). */
    private List<String> lastWarnings = List.of();
    private String lastWarningsFile = "";
    /** Starts the status line of an open while the mapping of what was opened is being made, and once it is ready. */
    static final String MAPPING_NOTE = "Making the mapping… ", MAPPED_NOTE = "Mapping ready. ";
    private String meshName = "no mesh";
    private String textureName = "no texture";
    private BufferedImage photo;
    private Theme theme;

    public MainWindow(Theme theme) {
        super("FaceFit");
        this.theme = theme;
        JPanel content = new JPanel(new BorderLayout());
        content.setFocusable(true);
        // The canvas is heavyweight; keeping the focus on Swing lets the menu accelerators (1/2/3, W, S,
        // T, F) reach the menus.
        view.setFocusable(false);
        content.add(view, BorderLayout.CENTER);
        content.add(status, BorderLayout.SOUTH);
        setContentPane(content);
        documentWindow = new WindowDocument(this, document);
        fileMenu = new FileMenu(this);
        viewMenu = new ViewMenu(this);
        JMenuBar bar = new JMenuBar();
        bar.add(fileMenu.menu());
        bar.add(editMenu.menu());
        bar.add(new ScanMenu(this, documentWindow).menu());
        bar.add(viewMenu.menu());
        TeachMenu teach = new TeachMenu(this,
                () -> document.project().correspondences().isEmpty() ? Project.defaultProject() : document.project(),
                () -> TeachMenu.liveSession(editTools()));
        bar.add(teach.menu());
        bar.add(new HelpMenu(this).menu());
        setJMenuBar(bar);
        editTools = EditTools.install(this, view, document);
        craftMode = CraftMode.install(this, document, status::message, view::mesh, view::texture);
        bar.add(craftMode.menu().menu(), Math.min(3, bar.getMenuCount()));
        headView = HeadView.of(view, () -> setMode(ViewMode.TEXTURED));
        editTools.setViewTexture(headView::headTexture);
        editTools.setViewHead(headView::headMapped);
        editTools.setHeadShown(() -> !headView.showsPainting());
        paintMenu = new PaintMenu(this, headView, document, status::message).install(craftMode.menu().menu());
        editTools.onMappingProgress(busy -> {
            if (busy) {
                status.startBusy("Preparing the mapping…");
                return;
            }
            status.endBusy();
            if (editTools.preparing()) return; // a newer build runs
            String m = status.messageText();
            if (m.startsWith(MAPPING_NOTE)) status.message(MAPPED_NOTE + m.substring(MAPPING_NOTE.length()));
            else if (m.startsWith("Preparing the mapping") || m.startsWith("Default project") || m.startsWith("Default head")) {
                status.message("Mapping ready: Points and Template modes are on");
            }
        });
        editMenu.menu().addSeparator();
        editMenu.menu().add(suggestPoints.item());
        editMenu.installExtraKeys(content);
        editMenu.onReport(status::message);
        editTools.onSessionStarted(() -> {
            headView.mappingStarted();
            suggestPoints.attach();
            editMenu.update();
        });
        suggestPoints.listenTo(document);
        editTools.onStatus(status::message);
        FileDrop drop = new FileDrop(this);
        setTransferHandler(drop);
        drop.installOn(view);
        view.onGlInfo(status::showGl);
        status.onMessageClick(() -> messages().showLog(status.log()));
        view.onError(msg -> SwingUtilities.invokeLater(() -> {
            status.message(msg);
            showError("3D view unavailable", msg);
        }));
        view.setBackgroundGradient(theme.viewTop, theme.viewBottom);
        sizeToScreen();
    }

    /** 70 % of the screen's usable area, centred, never smaller than 800 × 560. */
    private void sizeToScreen() {
        setMinimumSize(new Dimension(800, 560));
        GraphicsConfiguration gc = getGraphicsConfiguration();
        Rectangle screen = gc.getBounds();
        Insets in = getToolkit().getScreenInsets(gc);
        int w = screen.width - in.left - in.right, h = screen.height - in.top - in.bottom;
        setSize(Math.max(800, (int) (w * 0.7)), Math.max(560, (int) (h * 0.7)));
        setLocationRelativeTo(null);
    }

    /**
     * Shows a mesh that is already in memory. While its mapping is being made it is drawn untextured (never the photo
     * on its own UVs); the mapped head and its texture then replace it together.
     */
    public void showMesh(Mesh mesh, String name) {
        meshName = name;
        headView.headMesh(mesh);
        status.showMesh(name, mesh);
        if (editTools.meshShown(mesh)) headView.headTexture(null);
        updateTitle();
    }

    /**
     * Shows a photo. With a mesh shown, the view keeps the head, its UVs and texture until the photo's mapping is ready,
     * then shows the newly mapped head with it in one step ({@link EditTools#setViewHead}).
     */
    public void showTexture(BufferedImage image, String name) {
        textureName = name;
        photo = image;
        suggestPoints.photoChanged();
        if (!editTools.textureShown(image)) headView.headTexture(image);
        status.showTexture(name, image.getWidth(), image.getHeight());
        if (view.mode() != ViewMode.TEXTURED) setMode(ViewMode.TEXTURED);
    }

    /**
     * The project's texture as read (the photo the operator picks on); the 3D view may show its
     * rendering texture instead ({@link org.facefit.texture.RestOfHeadFill}, made in the background).
     */
    public BufferedImage photo() { return photo; }

    void updateTitle() {
        setTitle("FaceFit — " + document.displayName() + (document.isDirty() ? " (unsaved)" : "") + " — " + meshName);
    }

    /** Opens each file as a mesh, a photo or a project, by its extension or else its content ({@link FileKinds}). */
    public void open(List<Path> files) {
        for (Path f : files) {
            switch (FileKinds.kind(f)) {
                case MESH -> openMesh(f);
                case IMAGE -> openTexture(f);
                case PROJECT -> documentWindow.files().open(f);
                default -> showError("Cannot open file", f + ": not a mesh (.obj, .ply, .stl, .gltf, .glb), "
                        + "a photo (.png, .jpg, .jpeg, .bmp) or a project (.facefit.json)");
            }
        }
    }

    /**
     * File → Open mesh…: reads a mesh in the background and makes it the project's mesh
     * ({@link SourceChanges}: the document is modified; a mesh of other vertices/triangles asks what to
     * do with the points, and Cancel leaves everything as it was). Its material's texture (MTL
     * {@code map_Kd}, a glTF's image file) comes with it and becomes the project's texture too, as
     * does a texture embedded in the file (a {@code .glb}), a second undoable step either way.
     */
    public BackgroundLoad<MeshReadResult> openMesh(Path file) {
        return BackgroundLoad.start(this, file, FileReaders::mesh, r -> {
            String change = sources.meshOpened(file, r.mesh());
            if (change == null) {
                status.message("Opening " + file.getFileName() + " cancelled: the project keeps its mesh");
                return;
            }
            meshLoaded(file, r, change);
            Optional<Path> material = FileReaders.materialTexture(r.mesh(), file);
            if (material.isPresent()) openTexture(material.get(), true);
            else if (r.texture() != null) embeddedTextureOpened(file, r);
        });
    }

    /** File → Open texture…: reads an image in the background and makes it the project's texture ({@link SourceChanges}). */
    public BackgroundLoad<BufferedImage> openTexture(Path file) {
        return openTexture(file, false);
    }

    /** {@code withMesh}: the material texture of a mesh just opened (one more step in that mesh's history). */
    private BackgroundLoad<BufferedImage> openTexture(Path file, boolean withMesh) {
        return BackgroundLoad.start(this, file, FileReaders::image, img -> {
            String change = sources.textureOpened(file, img, withMesh);
            textureLoaded(file, img, change);
        });
    }

    /** Shows a project's mesh file (the project already names it: nothing in the project changes). */
    BackgroundLoad<MeshReadResult> loadMesh(Path file) {
        return BackgroundLoad.start(this, file, FileReaders::mesh, r -> meshLoaded(file, r, "Opened " + file.getFileName()));
    }

    /** Shows a project's texture file (the project already names it). */
    BackgroundLoad<BufferedImage> loadTexture(Path file) {
        return BackgroundLoad.start(this, file, FileReaders::image, img -> textureLoaded(file, img, "Opened " + file.getFileName()));
    }

    private void meshLoaded(Path file, MeshReadResult r, String line) {
        showMesh(r.mesh(), file.getFileName().toString());
        recent.add(file);
        fileMenu.refreshRecent();
        List<String> w = r.warnings();
        lastWarnings = w;
        lastWarningsFile = file.getFileName().toString();
        if (w.isEmpty()) status.message(withMappingNote(line));
        else status.messageWithDetails(withMappingNote(line + " — " + w.get(0)), w.size(), this::showMessages);
        if (messages != null && messages.isVisible()) showMessages();
    }

    /** The texture a mesh file carries inside it becomes the project's texture (the project names the mesh file). */
    private void embeddedTextureOpened(Path file, MeshReadResult r) {
        BufferedImage img = ImageFiles.toBufferedImage(r.texture());
        String change = sources.textureOpened(file, img, true);
        showTexture(img, file.getFileName().toString());
        String line = "Using the " + img.getWidth() + " × " + img.getHeight() + " texture embedded in " + file.getFileName()
                + ": " + change;
        if (r.warnings().isEmpty()) status.message(withMappingNote(line));
        else status.messageWithDetails(withMappingNote(line), r.warnings().size(), this::showMessages);
    }

    /** The messages window with every warning of the last mesh read (the status bar's "N warnings…"). */
    void showMessages() {
        messages().show(lastWarningsFile, lastWarnings);
    }

    private void textureLoaded(Path file, BufferedImage img, String line) {
        showTexture(img, file.getFileName().toString());
        recent.add(file);
        fileMenu.refreshRecent();
        status.message(withMappingNote(line));
    }

    /** {@code line}, saying first (a long line is clipped at its end) while the mapping of what it opened is being made. */
    private String withMappingNote(String line) {
        return editTools.preparing() ? MAPPING_NOTE + line : line;
    }

    public void setMode(ViewMode mode) {
        view.setMode(mode);
        viewMenu.selectMode(mode);
        status.message(mode.label());
    }

    public void setTheme(Theme t) {
        theme = t;
        t.remember();
        t.install();
        view.setBackgroundGradient(t.viewTop, t.viewBottom);
        viewMenu.selectTheme(t);
    }

    /** A one-line problem for the user; never a stack trace. */
    public void showError(String title, String message) {
        if (!Dialogs.current().error(this, title, message)) status.message(message);
    }

    public GLView view() { return view; }

    /** The 3D view shown: Craft mode's while it is showing, else the workbench's (the View menu's camera keys move it). */
    GLView cameraView() { return craftMode.isActive() && craftMode.view() != null ? craftMode.view() : view; }
    public EditTools editTools() { return editTools; }
    public CraftMode craftMode() { return craftMode; }
    public ProjectDocument document() { return document; }
    public EditMenu editMenu() { return editMenu; }
    /** Edit → Suggest points (the tests start it directly). */
    SuggestPoints suggestPoints() { return suggestPoints; }
    public DocumentFiles documentFiles() { return documentWindow.files(); }
    WindowDocument documentWindow() { return documentWindow; }

    /** Closes as the close box does: the unsaved-changes prompt first. */
    public void requestClose() {
        dispatchEvent(new WindowEvent(this, WindowEvent.WINDOW_CLOSING));
    }
    StatusBar status() { return status; }
    RecentFiles recent() { return recent; }
    Theme theme() { return theme; }
    String meshName() { return meshName; }
    String textureName() { return textureName; }
    ViewMenu viewMenu() { return viewMenu; }
    /** Craft → Paint from photo… and Painting stages…. */
    public PaintMenu paintMenu() { return paintMenu; }

    /** The main view as the head or a painted face ({@link MainHeadView}): the head's mesh and texture go through it. */
    public MainHeadView headView() { return headView; }
    SourceChanges sourceChanges() { return sources; }
    FileMenu fileMenu() { return fileMenu; }
    MessagesWindow messages() {
        if (messages == null) messages = new MessagesWindow(this);
        return messages;
    }
}
