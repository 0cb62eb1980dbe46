package org.facefit.ui.edit;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.event.ActionEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import javax.swing.AbstractAction;
import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.JMenu;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JToggleButton;
import java.util.function.Consumer;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import javax.swing.SwingWorker;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.render.CornerFrames;
import org.facefit.render.OverlayPoint;
import org.facefit.texture.OpeningCaps;
import org.facefit.ui.view.GLView;
import org.facefit.ui.doc.ProjectDocument;

/**
 * Puts the editor into a main window: a side panel (mode buttons, active contour, snapping, the
 * {@link TexturePanel}, the {@link CorrespondenceList}, the {@link TemplatePanel}), a Mapping menu,
 * Delete/Escape keys, the overlays of the 3D view and the camera filter. When a mesh and a texture
 * are shown it builds a {@link MappingSession} in the background (the document's project, or the
 * default project when the document has no correspondences) and posts edits to the document.
 */
public final class EditTools {
    /** Width of the east column (points table, template panel), pixels. */
    static final int SIDE_WIDTH = 300;
    private final JFrame window;
    private final GLView view;
    private final ProjectDocument document;
    private final RenderingTexture renderingTexture;
    private Consumer<java.awt.image.BufferedImage> viewTexture;
    /** Where a mapped head goes with its texture, in one step (default: straight into the 3D view, the camera kept). */
    private java.util.function.BiConsumer<Mesh, BufferedImage> viewHead;
    /** The column at the window's east side: the points table and the template panel. */
    private final JPanel side = new JPanel(new BorderLayout());
    private final TextureWorkspace workspace = new TextureWorkspace();
    private WorkbenchSplit split;
    private final MessageLine message = new MessageLine("Open a head and a photo to start mapping.");
    private final MappingMenu menu = new MappingMenu(this::setMode, this::deleteSelection,
            on -> { if (this.controller != null) this.controller.picker().setSnapping(on); });
    private final Map<EditMode, JToggleButton> modeButtons = new EnumMap<>(EditMode.class);
    private EditController controller;
    private TexturePanel texturePanel;
    private BufferedImage texture;
    private SwingWorker<SessionEditModel, Void> starting;
    private Mesh mesh, restShape;
    /** The controller dropped by the last rebuild, until its successor exists. */
    private EditController retiredController;
    /** One session build at a time (two cores; each maps its own copy of the rest shape). */
    private final Object buildLock = new Object();
    private EditMouse viewMouse;
    private DragWorker dragWorker;
    private final CornerFrames frames = new CornerFrames();
    private List<OverlayPoint> shownPoints = List.of();
    private MouseAdapter popupMouse;
    private Runnable sessionStarted = () -> { };
    private Consumer<String> status = s -> { };
    /** Whether the 3D view shows the head (not a painting in its place): drags draw their live frames only then. */
    private java.util.function.BooleanSupplier headShown = () -> true;
    /** Mapping builds wait for this before they run (the window's first frame at start-up), or null. */
    private java.util.concurrent.CompletionStage<?> sessionGate;
    /** Told true when a mapping starts being prepared and false when it is done (event thread). */
    private java.util.function.Consumer<Boolean> mappingProgress = busy -> { };

    private EditTools(JFrame window, GLView view, ProjectDocument document) {
        this.window = window;
        this.view = view;
        this.document = document;
        this.viewTexture = view::setTexture;
        this.viewHead = (m, t) -> {
            view.replaceMesh(m);
            view.setTexture(t);
        };
        this.renderingTexture = new RenderingTexture(img -> viewTexture.accept(img));
    }

    /** Where the rendering texture of the mapping goes (default: straight into the 3D view); event thread. */
    public void setViewTexture(Consumer<java.awt.image.BufferedImage> c) {
        viewTexture = java.util.Objects.requireNonNull(c);
    }

    /**
     * Where a new mapping's head and its texture go together once the mapping is ready (default: the 3D view, the
     * camera kept), the previous head and texture being shown until then; event thread.
     */
    public void setViewHead(java.util.function.BiConsumer<Mesh, BufferedImage> c) {
        viewHead = java.util.Objects.requireNonNull(c);
    }

    /**
     * Adds the editor to {@code window}: the side panel at the east of its content pane (a BorderLayout)
     * and the Mapping menu in its menu bar.
     */
    public static EditTools install(JFrame window, GLView view, ProjectDocument document) {
        EditTools t = new EditTools(window, view, document);
        t.buildShell();
        return t;
    }

    public EditController controller() { return controller; }
    public TexturePanel texturePanel() { return texturePanel; }
    /** The texture workspace beside the 3D view. */
    public TextureWorkspace workspace() { return workspace; }
    /** The split between the 3D view and the texture workspace. */
    public WorkbenchSplit split() { return split; }
    public JMenu menu() { return menu.menu(); }
    /** The 3D view's editing mouse (drag-step counts and times for measurements). */
    public EditMouse viewMouse() { return viewMouse; }
    /** The worker running template drag steps (measurements and tests), or null before a session. */
    public DragWorker dragWorker() { return dragWorker; }

    /** Where the preparation of a mapping is shown (the window's status bar): true at its start, false at its end. */
    public void onMappingProgress(java.util.function.Consumer<Boolean> progress) { mappingProgress = progress; }

    /** Where a mapping build that failed, was cancelled or has a problem is reported besides the editor's line (the status bar). */
    public void onStatus(Consumer<String> s) { status = s == null ? x -> { } : s; }

    /** Tells whether the 3D view shows the head; while it shows something else (a painting) drags keep it as it is. */
    public void setHeadShown(java.util.function.BooleanSupplier shown) { headShown = java.util.Objects.requireNonNull(shown); }

    /** Runs each time a mapping session is ready (the Edit menu: undo steps waiting for it can run now). */
    public void onSessionStarted(Runnable r) { sessionStarted = r == null ? () -> { } : r; }

    /** Mapping builds run once {@code gate} completes (at start-up: the first head frame, which they would slow on two cores). */
    public void holdSessionsUntil(java.util.concurrent.CompletionStage<?> gate) { sessionGate = gate; }

    /** Stops the JIT's throwaway warm-up drag between its steps (the window is closing: it only costs the quit time). */
    public static void stopWarmup() { JitWarmup.stop(); }

    /** The running session start, or null (tests wait on it). */
    public SwingWorker<SessionEditModel, Void> starting() { return starting; }

    /** Whether a mapping is being prepared for the shown mesh and texture. */
    public boolean preparing() { return starting != null && !starting.isDone(); }

    private void buildShell() {
        side.add(message.component(), BorderLayout.SOUTH);
        side.setPreferredSize(new Dimension(SIDE_WIDTH, 600));
        side.setMinimumSize(new Dimension(SIDE_WIDTH, 200));
        java.awt.Container content = window.getContentPane();
        content.remove(view);
        view.setMinimumSize(new Dimension(200, 200));
        workspace.setMinimumSize(new Dimension(200, 200));
        split = new WorkbenchSplit(view, workspace, WorkbenchSplit.node());
        content.add(split, BorderLayout.CENTER);
        content.add(side, BorderLayout.EAST);
        if (window.getJMenuBar() != null) window.getJMenuBar().add(menu.menu(), Math.min(2, window.getJMenuBar().getMenuCount()));
        JComponent root = window.getRootPane();
        root.getInputMap(JComponent.WHEN_IN_FOCUSED_WINDOW).put(KeyStroke.getKeyStroke(KeyEvent.VK_ESCAPE, 0), "facefit.edit.escape");
        root.getActionMap().put("facefit.edit.escape", new AbstractAction() {
            @Override public void actionPerformed(ActionEvent e) { escape(); }
        });
        view.setCameraFilter(this::cameraAccepts);
    }

    /**
     * Called by the window when it shows a texture: with a mesh shown, the mapping is built again (the texture's
     * size and the project's texture points may have changed) and the head with the new texture goes to the view
     * when it is ready ({@link #setViewHead}). Returns whether a mapping is being made for it: if not, the caller
     * shows the texture itself.
     */
    public boolean textureShown(BufferedImage image) {
        texture = image;
        renderingTexture.photoShown(image);
        if (mesh == null) return false;
        startSession();
        return true;
    }

    /**
     * Called by the window when it shows a mesh: starts the mapping if a texture is there. Returns whether a mapping
     * is being made (its UVs and texture then come with {@link #setViewHead}).
     */
    public boolean meshShown(Mesh mesh) {
        this.mesh = mesh;
        this.restShape = mesh == null ? null : mesh.copy();
        startSession();
        return preparing();
    }

    /**
     * The shown mesh's shape before any template deformed it (the session writes its positions), or
     * null: what a rebuilt session starts from, and where the points of the old mesh were.
     */
    public Mesh restMesh() { return restShape; }

    /**
     * Builds the mapping session in the background for the shown mesh and texture, on the
     * document's project (the embedded default project when the document is still the empty one on
     * the embedded head). The session maps a copy of the mesh's rest shape, so that the stored template
     * parameters are applied once and the view keeps the previous head, its UVs and texture until the new
     * mapping and its rendering texture are ready; then both go to the view in one step ({@link #setViewHead}).
     * A mapping that fails shows the texture on the mesh's own UVs. Builds run one at a time (two cores), a
     * newer one wins: it cancels the one before, whose untangle (the longest part on a big head: seconds to a
     * minute at 51k vertices, cold) then stops between optimiser steps. No modal window: the panel's message
     * line says it, and {@link #onMappingProgress} (the status bar) shows progress.
     */
    private void startSession() {
        detach();
        if (starting != null && !starting.isDone()) starting.cancel(false);
        if (texture == null || mesh == null) return;
        Project doc = document.project();
        boolean emptyDefault = doc.correspondences().isEmpty() && Project.EMBEDDED_HEAD.equals(doc.meshSource());
        Project project = emptyDefault ? Project.defaultProject() : doc;
        message.setText("Preparing the mapping…");
        mappingProgress.accept(true);
        starting = new MappingBuild(project, restShape, texture, buildLock, this::built);
        SwingWorker<SessionEditModel, Void> build = starting;
        if (sessionGate == null || sessionGate.toCompletableFuture().isDone()) build.execute();
        else sessionGate.whenComplete((r, e) -> build.execute());
    }

    /** A build ended (event thread): the newest one shows its head and starts the editor on it. */
    private void built(MappingBuild b) {
        try {
            finish(b);
        } finally {
            mappingProgress.accept(false);
        }
    }

    private void finish(MappingBuild b) {
        if (starting != b) return; // another mesh came meanwhile
        if (b.isCancelled()) {
            message.setText("Preparing the mapping was cancelled; open the mesh or texture again to map.");
            status.accept(message.getText());
            return;
        }
        SessionEditModel m;
        try {
            m = b.get();
        } catch (Exception e) {
            Throwable t = e.getCause() != null ? e.getCause() : e;
            viewHead.accept(b.rest().copy(), b.photo());
            message.setText("No mapping for this mesh: " + t.getMessage());
            status.accept(message.getText());
            return;
        }
        try {
            if (b.project() != document.project()) document.replace(b.project(), null, false);
            document.setMappingSession(m.session());
            viewHead.accept(m.mesh(), b.filled() != null ? b.filled() : b.photo());
            renderingTexture.shownWith(m.session(), b.filled());
            start(m);
            sessionStarted.run();
        } catch (RuntimeException e) {
            message.setText("No mapping for this mesh: " + e.getMessage());
            status.accept(message.getText());
            return;
        }
        // Success is the editor's line; the status bar keeps what the operator did (a fit, an open, an undo).
        if (m.problem() != null) status.accept("The mapping has a problem: " + m.problem());
    }

    /** Drops the editor of the previous mesh (its listeners, overlays and panels). */
    private void detach() {
        renderingTexture.retire();
        if (controller == null) return;
        controller.retire();
        retiredController = controller;
        controller.setMode(EditMode.VIEW);
        dragWorker.shutdown();
        view.removeMouseListener(viewMouse);
        view.removeMouseMotionListener(viewMouse);
        view.removeMouseListener(popupMouse);
        view.setOverlays(List.of(), EditOverlays.POINT_DIAMETER, List.of());
        controller = null;
        texturePanel = null;
        menu.enableModes(false);
        side.removeAll();
        side.add(message.component(), BorderLayout.SOUTH);
        side.revalidate();
        side.repaint();
        workspace.clear();
        modeButtons.clear();
    }

    private void start(SessionEditModel model) {
        side.removeAll();
        view.setCaps(OpeningCaps.plan(model.mesh(), OpeningCaps.faceVertices(model.mesh(), model.session().snapshot().regionTriangles())));
        controller = new EditController(model, new ViewPort(view.camera(), view::getWidth, view::getHeight), document::postEdit);
        // edits made with the controller of the session this one replaces now go to this one
        if (retiredController != null) retiredController.replacedBy(controller);
        retiredController = null;
        controller.setBackground(new SwingBackground());
        dragWorker = new DragWorker(new DragFrames(view, frames, model.mesh(), headShown, status));
        controller.setDragSteps(dragWorker);
        JitWarmup.startOnce();
        DragWorker worker = dragWorker;
        model.setBeforeChange(worker::awaitPrepared);
        controller.setDragPreparer(name -> {
            // Only a mapped session: prepareDrag would otherwise precompute, writing the mesh off the event thread.
            if (model.session().isPrecomputed() && !model.session().isDragging()) worker.prepare(() -> model.session().prepareDrag(name));
        });
        controller.onProblem(message::setText);
        controller.onHover(h -> {
            if (h != null) message.setText("Under the mouse: " + h.template() + " " + h.curve() + " — a press drags it ("
                    + DepthModifier.current().label() + ": depth h, Shift: width L). Where curves lie on one another, "
                    + "the Curve box chooses.");
        });
        texturePanel = new TexturePanel(controller);
        texturePanel.setImage(texture);
        texturePanel.setAfterMove(view.scheduler()::requestFrame);
        buildPanels();
        message.setText("Points: click the head, then the photo. Template: drag a curve ("
                + DepthModifier.current().label() + ": depth, Shift: width).");
        side.revalidate();
        viewMouse = new EditMouse(controller, false, e -> new double[] {e.getX(), e.getY()}, view.scheduler()::requestFrame);
        view.addMouseListener(viewMouse);
        view.addMouseMotionListener(viewMouse);
        popupMouse = new PointPopup(controller, view);
        view.addMouseListener(popupMouse);
        controller.addListener(this::updateView);
        controller.addListener(() -> message.showBusy(controller.isBusy()));
        EditController shown = controller;
        controller.addListener(() -> renderingTexture.update(shown, model.session()));
        renderingTexture.update(controller, model.session());
        controller.addPreviewListener(this::updateCurves);
        updateView();
    }

    /** The tool row of the texture workspace and the east column (points table, templates) for the new controller. */
    private void buildPanels() {
        modeButtons.clear();
        modeButtons.putAll(workspace.installTools(controller, this::setMode));
        menu.enableModes(true);
        workspace.show(texturePanel, controller);
        CorrespondenceList list = new CorrespondenceList(controller);
        TemplatePanel templates = new TemplatePanel(controller);
        JScrollPane scroll = new JScrollPane(list);
        scroll.setPreferredSize(new Dimension(SIDE_WIDTH, 150));
        scroll.setMinimumSize(new Dimension(SIDE_WIDTH, 120));
        side.add(scroll, BorderLayout.CENTER);
        JPanel south = new JPanel(new BorderLayout());
        south.add(templates, BorderLayout.NORTH);
        south.add(message.component(), BorderLayout.SOUTH);
        side.add(south, BorderLayout.SOUTH);
    }

    private void updateView() {
        shownPoints = EditOverlays.points(controller);
        view.setOverlays(shownPoints, EditOverlays.POINT_DIAMETER, EditOverlays.curves(controller));
    }

    /** A drag moved only the dragged curves: the points stay as drawn (the model may be busy on the worker). */
    private void updateCurves() {
        view.setOverlays(shownPoints, EditOverlays.POINT_DIAMETER, EditOverlays.curves(controller));
    }

    public void setMode(EditMode m) {
        if (controller == null) return;
        controller.setMode(m);
        modeButtons.get(m).setSelected(true);
        menu.select(m);
    }

    private void deleteSelection() {
        if (controller != null) controller.viewState().deleteSelection();
    }

    private void escape() {
        if (controller == null) return;
        controller.viewState().escape();
        controller.textureState().escape();
    }

    /**
     * The camera keeps right/middle drags always and left drags in View mode, and in Template mode
     * when the press did not grab a curve.
     */
    private boolean cameraAccepts(MouseEvent e) {
        if (controller == null || !SwingUtilities.isLeftMouseButton(e)) return true;
        return switch (controller.mode()) {
            case VIEW -> true;
            case POINTS -> false;
            case TEMPLATE -> !controller.viewState().isDragging();
        };
    }
}
