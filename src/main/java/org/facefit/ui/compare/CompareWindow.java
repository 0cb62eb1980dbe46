package org.facefit.ui.compare;

import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.EventQueue;
import java.awt.GridLayout;
import java.awt.Window;
import java.awt.event.ActionEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;

import javax.swing.AbstractAction;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import org.facefit.ui.doc.EscapeCloses;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JToolBar;
import javax.swing.KeyStroke;
import javax.swing.SwingConstants;
import javax.swing.SwingUtilities;
import javax.swing.SwingWorker;

import org.facefit.image.io.ImageFiles;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.quality.MappingQuality;
import org.facefit.render.Camera;
import org.facefit.render.Polyline;
import org.facefit.teach.TeachData;
import org.facefit.teach.TeachJob;
import org.facefit.texture.RestOfHeadFill;
import org.facefit.ui.view.GLView;

/**
 * Compare and judge: the mapping without templates and with templates side by side
 * in two 3D views (the paper's Fig. 9b vs 9c), an optional per-triangle distortion heat-map
 * (L2 / L∞ stretch, σ1/σ2) with its legend, and the mappings' numbers. Keys: H heat-map, M next
 * metric, L log/linear, Z zoom on the mouth / whole head. {@link #setMappings} (or
 * {@link #follow(MappingSession)}) updates everything when a mapping changes.
 */
public final class CompareWindow extends JFrame {
    /**
     * One mapping to show.
     *
     * @param positions        #V by 3
     * @param triangles        #F by 3
     * @param uv               #V by 2 (v up)
     * @param quality          its quality over {@code qualityTriangles}
     * @param qualityTriangles mesh triangle id of each of the quality's per-triangle values
     * @param focus            a box to zoom on (min x, y, z, max x, y, z) or null
     */
    public record Mapping(double[] positions, int[] triangles, double[] uv, MappingQuality quality, int[] qualityTriangles,
                          double[] focus) {}

    /** Colour of the template curves drawn over the models. */
    static final int CURVE_RGB = 0x00B7FF;
    private final GLView without = new GLView(), with = new GLView();
    private final JLabel withoutTitle = new JLabel("without templates (Fig. 9b)", SwingConstants.CENTER),
            withTitle = new JLabel("with templates (Fig. 9c)", SwingConstants.CENTER);
    private final ColorLegend legend = new ColorLegend();
    private final MetricsPanel metrics = new MetricsPanel();
    private final JCheckBox heat = new JCheckBox("Heat-map (H)");
    private final JComboBox<DistortionMetric> metric = new JComboBox<>(DistortionMetric.values());
    private final JComboBox<HeatMap.Scale> scale = new JComboBox<>(HeatMap.Scale.values());
    private final JComboBox<HeatMap.Range> range = new JComboBox<>(HeatMap.Range.values());
    private final JButton zoom = new JButton("Zoom on mouth (Z)");
    private Mapping a, b;
    private boolean zoomed;
    private final CountDownLatch ready = new CountDownLatch(1);
    private boolean fillOutside = true;

    /** Computes the project's mapping, and with a template changed (the teaching pipeline's remap), in the background. */
    public static CompareWindow open(Window owner, Project project) {
        return open(owner, project, null);
    }

    /**
     * As {@link #open(Window, Project)}; with a live session (the editor's), the "with templates" side
     * then shows that session's mesh and UVs and follows its drags ({@link #follow}).
     */
    public static CompareWindow open(Window owner, Project project, MappingSession live) {
        CompareWindow w = new CompareWindow();
        w.setFillOutside(project.mapping().fillsOutside());
        w.setLocationRelativeTo(owner);
        w.setVisible(true);
        TeachJob.start(project, EventQueue::invokeLater, data -> {
            w.show(data);
            if (live != null) {
                w.withTitle.setText("with templates: the editor's current model (Fig. 9c)");
                w.follow(live);
                w.setMappings(w.a, w.current(live));
            }
        }, problem -> w.withoutTitle.setText("cannot map this project: " + problem));
        return w;
    }

    public CompareWindow() {
        super("Compare — mapping without / with templates");
        setDefaultCloseOperation(DISPOSE_ON_CLOSE);
        EscapeCloses.install(this);
        heat.setToolTipText("Colour each face triangle by the chosen distortion (H)");
        metric.setToolTipText("The per-triangle distortion the heat-map shows, over the face region (M: next)");
        scale.setToolTipText("Logarithmic or linear colour scale (L)");
        range.setToolTipText("The values the colours span: robust (percentiles) or the full range");
        zoom.setToolTipText("Frame the mouth, or the whole head again (Z)");
        metrics.setToolTipText("Face region only: the triangles inside the face border (map's summary also gives the whole head)");
        legend.setToolTipText("The heat-map's colours and the values they stand for");
        scale.setSelectedItem(HeatMap.Scale.LOG);
        JPanel views = new JPanel(new GridLayout(1, 2, 4, 0));
        views.add(titled(without, withoutTitle));
        views.add(titled(with, withTitle));
        without.setFocusable(false);
        with.setFocusable(false);
        JToolBar bar = new JToolBar();
        bar.setFloatable(false);
        bar.add(heat);
        bar.add(new JLabel("  metric "));
        bar.add(metric);
        bar.add(new JLabel("  scale "));
        bar.add(scale);
        bar.add(new JLabel("  range "));
        bar.add(range);
        bar.addSeparator();
        bar.add(zoom);
        legend.setBorder(BorderFactory.createEmptyBorder(4, 4, 4, 4));
        metrics.setBorder(BorderFactory.createEmptyBorder(4, 8, 4, 8));
        JPanel content = new JPanel(new BorderLayout());
        content.add(bar, BorderLayout.NORTH);
        content.add(views, BorderLayout.CENTER);
        content.add(legend, BorderLayout.EAST);
        content.add(metrics, BorderLayout.SOUTH);
        setContentPane(content);
        heat.addActionListener(e -> updateHeat());
        metric.addActionListener(e -> updateHeat());
        scale.addActionListener(e -> updateHeat());
        range.setSelectedItem(HeatMap.Range.ROBUST);
        range.addActionListener(e -> updateHeat());
        zoom.addActionListener(e -> toggleZoom());
        key(content, "H", () -> { heat.setSelected(!heat.isSelected()); updateHeat(); });
        key(content, "M", () -> metric.setSelectedIndex((metric.getSelectedIndex() + 1) % metric.getItemCount()));
        key(content, "L", () -> scale.setSelectedIndex(1 - scale.getSelectedIndex()));
        key(content, "Z", this::toggleZoom);
        setSize(1400, 900);
    }

    private static JPanel titled(Component c, JLabel title) {
        JPanel p = new JPanel(new BorderLayout());
        p.add(title, BorderLayout.NORTH);
        p.add(c, BorderLayout.CENTER);
        c.setPreferredSize(new Dimension(560, 560));
        return p;
    }

    private static void key(JComponent c, String k, Runnable r) {
        c.getInputMap(JComponent.WHEN_IN_FOCUSED_WINDOW).put(KeyStroke.getKeyStroke(k), k);
        c.getActionMap().put(k, new AbstractAction() {
            @Override public void actionPerformed(ActionEvent e) { r.run(); }
        });
    }

    /** Shows the teaching pipeline's mapping (without) and its remap after the template change (with). */
    public void show(TeachData d) {
        double[] focus = mouthBox(d);
        Mapping w0 = new Mapping(d.positions(), d.triangles(), d.uv(), d.quality(), d.regionTriangles(), focus);
        Mapping w1 = d.remap() == null ? null
                : new Mapping(d.remap().positionsAfter(), d.triangles(), d.remap().uvAfter(), d.remap().qualityAfter(),
                        d.regionTriangles(), focus);
        if (d.remap() != null) withTitle.setText(String.format(Locale.ROOT, "with templates: %s %s %.4f → %.4f (Fig. 9c)",
                d.remap().template(), d.remap().parameter(), d.remap().before(), d.remap().after()));
        BufferedImage tex = ImageFiles.toBufferedImage(d.texture());
        without.setTexture(tex);
        with.setTexture(tex);
        fillOutside(d);
        setMappings(w0, w1);
        // the template curves over each model (fitted left, changed right)
        List<Polyline> before = new ArrayList<>();
        for (TeachData.TemplateFit t : d.templates()) for (double[] c : t.curves()) before.add(new Polyline(c, CURVE_RGB, 2f, false, true));
        without.updateRenderer(r -> r.setPolylines(before));
        if (d.remap() != null) {
            List<Polyline> after = new ArrayList<>();
            for (double[] c : d.remap().curvesAfter()) after.add(new Polyline(c, CURVE_RGB, 2f, false, true));
            with.updateRenderer(r -> r.setPolylines(after));
        }
    }

    /** Whether the 3D views show the rendering texture (mapping.fillOutside auto; default) or the photo as it is. */
    public void setFillOutside(boolean on) { fillOutside = on; }

    /**
     * Replaces the views' texture by the rendering texture of each side's mapping ({@link RestOfHeadFill},
     * 45–200 ms at 512², so off the event thread). The UVs of the rest of the head follow only the face
     * border, which a template drag does not move: the fill is not recomputed when the "with" side follows a session.
     */
    private void fillOutside(TeachData d) {
        if (!fillOutside) return;
        int[] mouth = null;
        for (TeachData.Contour c : d.contours()) if (c.name().startsWith("MOUTH")) { mouth = c.vertices(); break; }
        if (mouth == null) return;
        int[] mouthVertices = mouth;
        new SwingWorker<BufferedImage[], Void>() {
            @Override protected BufferedImage[] doInBackground() {
                Mesh m0 = Mesh.of(d.positions().clone(), d.triangles().clone());
                BufferedImage t0 = ImageFiles.toBufferedImage(RestOfHeadFill.prepare(d.texture(), m0, d.uv(), d.regionTriangles(),
                        RestOfHeadFill.cutHeight(d.positions(), mouthVertices), RestOfHeadFill.Config.DEFAULT).texture());
                if (d.remap() == null) return new BufferedImage[] {t0, t0};
                Mesh m1 = Mesh.of(d.remap().positionsAfter().clone(), d.triangles().clone());
                BufferedImage t1 = ImageFiles.toBufferedImage(RestOfHeadFill.prepare(d.texture(), m1, d.remap().uvAfter(),
                        d.regionTriangles(),
                        RestOfHeadFill.cutHeight(d.remap().positionsAfter(), mouthVertices), RestOfHeadFill.Config.DEFAULT).texture());
                return new BufferedImage[] {t0, t1};
            }
            @Override protected void done() {
                try {
                    BufferedImage[] t = get();
                    without.setTexture(t[0]);
                    with.setTexture(t[1]);
                } catch (Exception e) {
                    // keep the photo: the fill is cosmetic
                }
            }
        }.execute();
    }

    /** Replaces the mappings shown (event thread); {@code withTemplates} may be null. */
    public void setMappings(Mapping withoutTemplates, Mapping withTemplates) {
        boolean first = a == null;
        a = withoutTemplates;
        b = withTemplates;
        showMesh(without, a, first);
        if (b != null) showMesh(with, b, first);
        metrics.show(a == null ? null : a.quality(), b == null ? null : b.quality());
        updateHeat();
        ready.countDown();
    }

    /**
     * Follows a live session: after each template drag step, end of drag, texture remap and untangle, the "with
     * templates" side shows the session's mesh and UVs (copied on the session's thread, shown on the
     * event thread).
     */
    public void follow(MappingSession session) {
        int[][] region = {session.snapshot().regionTriangles()};
        MappingSession.Listener l = stage -> {
            if (stage != MappingSession.Stage.DRAG_STEP && stage != MappingSession.Stage.END_DRAG
                    && stage != MappingSession.Stage.TEXTURE_REMAP
                    && stage != MappingSession.Stage.UNTANGLE) return; // UNTANGLE: a settled texture-point move
            if (stage == MappingSession.Stage.END_DRAG) region[0] = session.snapshot().regionTriangles();
            Mapping now = current(session, region[0]);
            SwingUtilities.invokeLater(() -> setMappings(a, now));
        };
        session.addListener(l);
        addWindowListener(new WindowAdapter() {
            @Override public void windowClosed(WindowEvent e) { session.removeListener(l); }
        });
    }

    /** The session's current mapping (copies). */
    private Mapping current(MappingSession session) {
        return current(session, session.snapshot().regionTriangles());
    }

    private Mapping current(MappingSession session, int[] regionTriangles) {
        Mesh m = session.mesh();
        return new Mapping(m.positions().clone(), m.triangles().clone(), session.uvs(), session.faceQuality(), regionTriangles,
                a == null ? null : a.focus());
    }

    private void showMesh(GLView view, Mapping m, boolean fit) {
        if (m == null) return;
        Mesh mesh = Mesh.of(m.positions().clone(), m.triangles().clone());
        mesh.setTexCoords(m.uv().clone(), null);
        if (fit || view.mesh() == null) {
            view.setMesh(mesh);
        } else {
            // keep the camera: setMesh refits, so restore it afterwards
            Camera keep = new Camera(view.camera());
            view.setMesh(mesh);
            view.moveCamera(c -> c.set(keep));
        }
    }

    private void updateHeat() {
        if (a == null) return;
        DistortionMetric dm = (DistortionMetric) metric.getSelectedItem();
        HeatMap.Scale sc = (HeatMap.Scale) scale.getSelectedItem();
        HeatMap.Range rg = (HeatMap.Range) range.getSelectedItem();
        if (!heat.isSelected()) {
            without.updateRenderer(r -> r.setTriangleScalars(null, 0, 1, null));
            with.updateRenderer(r -> r.setTriangleScalars(null, 0, 1, null));
            legend.show(null, "");
            return;
        }
        // one range for both views so their colours compare
        HeatMap ha = HeatMap.of(dm.values(a.quality()), a.qualityTriangles(), a.triangles().length / 3, sc);
        HeatMap hb = b == null ? null : HeatMap.of(dm.values(b.quality()), b.qualityTriangles(), b.triangles().length / 3, sc);
        HeatMap shown = rangeOf(dm, sc, rg);
        apply(without, ha, shown);
        if (hb != null) apply(with, hb, shown);
        legend.show(shown, dm.label());
    }

    /** One range for both views (so their colours compare): over the values of both mappings. */
    private HeatMap rangeOf(DistortionMetric dm, HeatMap.Scale sc, HeatMap.Range rg) {
        double[] va = dm.values(a.quality());
        double[] vb = b == null ? new double[0] : dm.values(b.quality());
        double[] both = Arrays.copyOf(va, va.length + vb.length);
        System.arraycopy(vb, 0, both, va.length, vb.length);
        return HeatMap.of(both, null, both.length, sc, rg);
    }

    private static void apply(GLView v, HeatMap h, HeatMap range) {
        float lo = range.rendererMin(), hi = range.rendererMax();
        float[] s = h.scalars();
        v.updateRenderer(r -> r.setTriangleScalars(s, lo, hi, HeatMap.COLORS));
    }

    private void toggleZoom() {
        if (a == null || a.focus() == null) return;
        zoomed = !zoomed;
        zoom.setText(zoomed ? "Whole head (Z)" : "Zoom on mouth (Z)");
        for (GLView v : List.of(without, with)) {
            if (!zoomed) { v.refit(); continue; }
            double[] f = a.focus();
            v.moveCamera(c -> c.preset(Camera.Preset.FRONT)
                    .target((f[0] + f[3]) / 2, (f[1] + f[4]) / 2, (f[2] + f[5]) / 2)
                    .distance(2.2 * Math.max(f[3] - f[0], f[4] - f[1]) / Math.tan(Math.toRadians(c.fovYDegrees()) / 2) / 2));
        }
    }

    private static double[] mouthBox(TeachData d) {
        for (TeachData.Contour c : d.contours()) {
            if (!c.name().startsWith("MOUTH")) continue;
            double[] p = d.positions();
            double[] box = {1e9, 1e9, 1e9, -1e9, -1e9, -1e9};
            for (int v : c.vertices()) {
                for (int k = 0; k < 3; k++) {
                    box[k] = Math.min(box[k], p[3 * v + k]);
                    box[3 + k] = Math.max(box[3 + k], p[3 * v + k]);
                }
            }
            return box;
        }
        return null;
    }

    // ---- for tests ----
    public GLView withoutView() { return without; }
    public GLView withView() { return with; }
    public ColorLegend legend() { return legend; }
    public MetricsPanel metrics() { return metrics; }
    public CountDownLatch ready() { return ready; }
    public void setHeatMap(boolean on) { heat.setSelected(on); updateHeat(); }
    public void setMetric(DistortionMetric m) { metric.setSelectedItem(m); }
    public void setScale(HeatMap.Scale s) { scale.setSelectedItem(s); }
    public void setRange(HeatMap.Range r) { range.setSelectedItem(r); }
    public void setZoomed(boolean z) { if (zoomed != z) toggleZoom(); }
}
