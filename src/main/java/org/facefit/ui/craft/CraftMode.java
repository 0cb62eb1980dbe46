package org.facefit.ui.craft;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.event.ActionEvent;
import java.awt.image.BufferedImage;
import java.util.Arrays;
import java.util.HashSet;
import java.util.Optional;
import java.util.Set;
import java.util.function.Consumer;
import java.util.function.Supplier;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.JFrame;
import javax.swing.SwingWorker;
import org.facefit.anthropometry.AnthropometryReport;
import org.facefit.craft.CraftFace;
import org.facefit.craft.CraftGesture;
import org.facefit.craft.CraftSession;
import org.facefit.craft.CraftState;
import org.facefit.craft.PullMode;
import org.facefit.facespace.ContourCurve;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.facefit.paint.job.SavedPaintings;
import org.facefit.project.ProjectPainting;
import org.facefit.ui.doc.ProjectDocument;
import org.facefit.ui.edit.DepthModifier;
import org.facefit.ui.view.GLView;

/**
 * Craft mode of the main window (the paper's §3): the standard face in a 3D view of its own with the
 * eight contour curves and their handles ({@link CraftOverlays}), pulled with the mouse
 * ({@link CraftMouse}) through a {@link CraftSession}, the face following at every pointer move; the
 * {@link CraftPanel} (mode chooser, undo/redo/reset/export, anthropometry). A window shows either the
 * mapping workbench or Craft mode: {@link #install} puts both in {@link WorkbenchCards}, switched by a tool bar and the
 * {@link CraftMenu}. Each pull is one undoable edit of the document ({@link CraftEdit}) and the crafted
 * face is kept in the project ({@code Project.craft}), so it is saved with it and comes back when the
 * project is opened. Export writes the face with the project's painting when it has one (its paint-layout UVs and
 * texture), else with the texture shown on the head. Event thread only.
 */
public final class CraftMode {
    /** The anthropometry panel follows a drag at most this often (it is measured again at the release). */
    static final long MEASURE_EVERY_NANOS = 100_000_000L;
    private final JFrame window;
    private final ProjectDocument document;
    private final Consumer<String> status;
    private final Supplier<Mesh> uvSource;
    private final Supplier<BufferedImage> texture;
    private WorkbenchCards cards;
    private final Action undo = action("Undo pull", "Undo the last pull (or reset) of the face; the face comes back exactly", this::undo);
    private final Action redo = action("Redo pull", "Redo the pull undone last", this::redo);
    private final Action reset = action("Reset to standard face", "Back to the standard face (undoable)", this::reset);
    private final Action export = action("Export crafted face…", "Write the crafted face as glTF (.glb), PLY or OBJ + MTL", this::export);
    private final Action stepper = action("Step through a pull…", "The last pull step by step: the segment of interest, the Laplacian "
            + "solve, the FAE targets and the PCA rectification in each mode (paper 001 §3)", this::stepThrough);
    private final CraftMenu menu;
    private final CraftPanel panel;
    private GLView view;
    private CraftMouse mouse;
    private SwingWorker<CraftResources, Void> loading;
    private CraftResources resources;
    private PullMode mode = PullMode.GLOBAL;
    private boolean active;
    private int activeVertex = -1;
    private Set<Integer> outOfNorm = Set.of();
    private long lastMeasure;
    private String pulling = "";
    private int pullSteps;
    private long pullStepNanos;

    private CraftMode(JFrame window, ProjectDocument document, Consumer<String> status, Supplier<Mesh> uvSource,
            Supplier<BufferedImage> texture) {
        this.window = window;
        this.document = document;
        this.status = status;
        this.uvSource = uvSource;
        this.texture = texture;
        menu = new CraftMenu(this::setActive, this::setMode, undo, redo, reset, export);
        panel = new CraftPanel(undo, redo, reset, export, this::setMode);
        menu.menu().addSeparator();
        menu.add(new javax.swing.JMenuItem(stepper));
        menu.menu().getItem(menu.menu().getItemCount() - 1).setName("craft.menu.stepper");
        updateActions();
    }

    /**
     * Puts Craft mode into {@code window}: what its content pane (a BorderLayout) shows in the centre
     * and at the east becomes the mapping card, Craft mode the other card, and a tool bar at the north
     * switches them. The Craft menu is {@link #menu()}, for the caller's menu bar.
     *
     * @param uvSource the project's shown head (its UVs texture an export when it has the face's triangles)
     * @param texture  the texture shown on it, or null
     */
    public static CraftMode install(JFrame window, ProjectDocument document, Consumer<String> status, Supplier<Mesh> uvSource,
            Supplier<BufferedImage> texture) {
        CraftMode c = new CraftMode(window, document, status, uvSource, texture);
        c.cards = new WorkbenchCards(window.getContentPane(), c.panel, c::setActive);
        document.addListener((doc, change) -> c.documentChanged(change));
        return c;
    }

    private static Action action(String name, String tip, Runnable r) {
        Action a = new AbstractAction(name) {
            @Override
            public void actionPerformed(ActionEvent e) { r.run(); }
        };
        a.putValue(Action.SHORT_DESCRIPTION, tip);
        return a;
    }

    public CraftMenu menu() { return menu; }
    public boolean isActive() { return active; }
    /** Whether the face space is loaded and the face shown. */
    public boolean isReady() { return resources != null; }
    /** Craft mode's 3D view (null until Craft mode was first entered). */
    public GLView view() { return view; }
    /** The session (null until ready). */
    public CraftSession session() { return resources == null ? null : resources.session(); }
    /** The background load of the face space (null before the first entry), for tests. */
    public SwingWorker<?, ?> loading() { return loading; }
    /** Drag steps handled so far, and their total time (pull, overlays, panel) in ns: for measurements. */
    public long[] pullStepTimes() { return new long[] {pullSteps, pullStepNanos}; }
    /** The pointer handler (null until Craft mode was first entered), for measurements. */
    CraftMouse mouse() { return mouse; }
    CraftPanel panel() { return panel; }
    CraftFace face() { return resources.session().face(); }
    PullMode mode() { return mode; }

    /** Enters or leaves Craft mode (the first entry loads the face space in the background). */
    public void setActive(boolean on) {
        if (on && view == null) build();
        if (!on && resources != null && session().isPulling()) endPull();
        active = on;
        cards.show(on);
        menu.showActive(on);
        status.accept(on ? "Craft mode: drag a handle of a curve to pull it (Shift: any point of the face)" : "Mapping workbench");
        if (on && view != null) view.repaint();
    }

    private void build() {
        view = new GLView();
        view.setFocusable(false);
        view.setMinimumSize(new Dimension(200, 200));
        mouse = new CraftMouse(view, this);
        view.addMouseListener(mouse);
        view.addMouseMotionListener(mouse);
        view.setCameraFilter(e -> !mouse.grabbing());
        view.onError(msg -> status.accept("Craft view: " + msg));
        view.setMode(org.facefit.ui.view.ViewMode.SHADED);
        cards.setCraftView(view);
        loading = new SwingWorker<>() {
            @Override
            protected CraftResources doInBackground() {
                return CraftResources.load();
            }

            @Override
            protected void done() {
                try {
                    loaded(get());
                } catch (Exception e) {
                    Throwable t = e.getCause() != null ? e.getCause() : e;
                    panel.message("Craft mode is unavailable: " + t.getMessage());
                    status.accept(panel.messageText());
                }
            }
        };
        loading.execute();
    }

    private void loaded(CraftResources r) {
        resources = r;
        view.setMesh(r.session().mesh());
        applyProjectCraft();
        panel.message("Drag a handle (a dot on a curve) to pull the curve; Shift+drag pulls any point; "
                + DepthModifier.current().label() + " while dragging: up/down moves towards/away from you. "
                + "Other drags turn the view.");
        refresh(true);
        updateActions();
    }

    /** Shows the project's crafted face, or the standard face if it has none. */
    private void applyProjectCraft() {
        CraftSession s = session();
        if (s.isPulling()) s.cancelPull();
        Optional<CraftState> st = document.project().craft();
        int n = s.mesh().vertexCount();
        if (st.isPresent() && st.get().positions().length == 3 * n) {
            s.restore(st.get());
        } else {
            if (st.isPresent()) {
                status.accept("The project's crafted face has " + st.get().positions().length / 3 + " vertices, the standard face "
                        + n + ": showing the standard face");
            }
            if (!Arrays.equals(s.mesh().positions(), s.standardFace())) s.reset();
        }
        activeVertex = -1;
    }

    private void documentChanged(ProjectDocument.Change change) {
        if (change == ProjectDocument.Change.REPLACED && resources != null) {
            applyProjectCraft();
            refresh(true);
        }
        updateActions();
    }

    void setMode(PullMode m) {
        mode = m;
        menu.selectMode(m);
        panel.selectMode(m);
        status.accept("Craft mode: the next pulls are " + CraftMenu.label(m).toLowerCase(java.util.Locale.ROOT));
    }

    boolean beginCurve(ContourCurve curve, int index) {
        if (session().isPulling()) return false;
        PullMode m = session().hasFaceSpace() ? mode : PullMode.NONE;
        session().beginCurvePull(curve, index, m);
        activeVertex = face().curve(curve)[index];
        pulling = curve.name().toLowerCase(java.util.Locale.ROOT).replace('_', ' ') + " point " + index;
        refresh(false);
        return true;
    }

    boolean beginVertex(int vertex) {
        if (session().isPulling()) return false;
        session().beginVertexPull(vertex, session().hasFaceSpace() ? mode : PullMode.NONE);
        activeVertex = vertex;
        pulling = "vertex " + vertex;
        refresh(false);
        return true;
    }

    /** One drag step: {@code d} the total pull since the press, mesh units. */
    void pull(double[] d) {
        if (resources == null || !session().isPulling()) return;
        long t0 = System.nanoTime();
        session().drag(d[0], d[1], d[2]);
        boolean measure = t0 - lastMeasure > MEASURE_EVERY_NANOS;
        refresh(measure);
        pullSteps++;
        pullStepNanos += System.nanoTime() - t0;
        status.accept(String.format(java.util.Locale.ROOT, "Pulling %s by %.1f mm (%s)", pulling,
                Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) * CraftResources.MM_PER_UNIT, CraftMenu.label(mode).toLowerCase()));
    }

    /** Ends the open pull: one undoable edit, or nothing for a press without a move. */
    void endPull() {
        CraftSession s = session();
        if (s == null || !s.isPulling()) return;
        double[] d = s.currentDrag().pull();
        if (d == null || d[0] == 0 && d[1] == 0 && d[2] == 0) {
            s.cancelPull();
        } else {
            CraftGesture g = s.endPull();
            storeInProject();
            String what = "pull " + pulling;
            document.postEdit(new CraftEdit(s, what, this::changed));
            double[] p = g.pull();
            status.accept(String.format(java.util.Locale.ROOT, "Pulled %s by %.1f mm (%s)", pulling,
                    Math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) * CraftResources.MM_PER_UNIT, g.mode().id()));
        }
        refresh(true);
        updateActions();
    }

    void hover(int vertex, ContourCurve curve, int index) {
        if (vertex == activeVertex) return;
        activeVertex = vertex;
        refresh(false);
    }

    /** After an undo or redo of a craft edit. */
    private void changed() {
        storeInProject();
        activeVertex = -1;
        refresh(true);
    }

    private void storeInProject() {
        CraftSession s = session();
        boolean standard = s.gestures().isEmpty() && Arrays.equals(s.mesh().positions(), s.standardFace());
        document.project().setCraft(standard ? null : s.state());
    }

    private void undo() {
        if (document.editToUndo() instanceof CraftEdit) document.undo();
        updateActions();
    }

    private void redo() {
        if (document.editToRedo() instanceof CraftEdit) document.redo();
        updateActions();
    }

    private void reset() {
        CraftSession s = session();
        if (s == null || s.isPulling()) return;
        if (Arrays.equals(s.mesh().positions(), s.standardFace()) && s.gestures().isEmpty()) {
            status.accept("The face is the standard face already");
            return;
        }
        s.reset();
        storeInProject();
        document.postEdit(new CraftEdit(s, "reset to the standard face", this::changed));
        activeVertex = -1;
        refresh(true);
        status.accept("Back to the standard face (Undo pull brings the crafted face back)");
    }

    private void export() {
        if (resources == null) return;
        Optional<ProjectPainting> painting = document.project().painting();
        if (painting.isPresent()) {
            Mesh uv;
            BufferedImage tex;
            try {
                uv = SavedPaintings.mesh(painting.get());
                tex = ImageFiles.toBufferedImage(SavedPaintings.texture(painting.get()));
            } catch (RuntimeException e) {
                status.accept("The project's painting cannot be exported: " + e.getMessage());
                return;
            }
            CraftExportDialog.show(window, document, session().mesh(), uv, tex, status);
            return;
        }
        CraftExportDialog.show(window, document, session().mesh(), uvSource.get(), texture.get(), status);
    }

    /**
     * Opens the stepper on the last pull ({@link CraftSession#lastPullStages}); when the last step of
     * the history is not a pull, on {@link CraftStepper#DEMO} from the face as it is.
     */
    private void stepThrough() {
        if (resources == null || session().isPulling()) return;
        CraftStepper.open(window, resources, status);
    }

    private void updateActions() {
        boolean ready = resources != null;
        stepper.setEnabled(ready);
        undo.setEnabled(ready && document.canUndo() && document.editToUndo() instanceof CraftEdit);
        redo.setEnabled(ready && document.canRedo() && document.editToRedo() instanceof CraftEdit);
        reset.setEnabled(ready);
        export.setEnabled(ready);
    }

    /** Redraws the overlays (and with {@code measure} the anthropometry) for the face as it is now. */
    private void refresh(boolean measure) {
        if (resources == null) return;
        CraftFace f = face();
        if (measure) {
            lastMeasure = System.nanoTime();
            AnthropometryReport r = resources.measurer().measure(f.mesh().positions(), f.landmarks());
            panel.anthropometry().show(r);
            Set<Integer> out = new HashSet<>();
            for (String code : panel.anthropometry().rows().outOfNormLandmarks()) {
                Integer v = f.landmarks().get(code);
                if (v != null) out.add(v);
            }
            outOfNorm = out;
        }
        view.setOverlays(CraftOverlays.points(f, activeVertex, outOfNorm), CraftOverlays.HANDLE_PIXELS, CraftOverlays.curves(f));
        if (view.scheduler().isInteractive()) view.scheduler().requestFrame();
    }
}
