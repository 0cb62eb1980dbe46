package org.facefit.ui.edit;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.GridLayout;
import java.util.EnumMap;
import java.util.Locale;
import java.util.Map;
import java.util.function.Consumer;
import javax.swing.ButtonGroup;
import javax.swing.JButton;
import javax.swing.JComboBox;
import org.facefit.correspond.FeatureContour;
import javax.swing.JCheckBox;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JToggleButton;
import javax.swing.SwingConstants;

/**
 * The texture workspace beside the 3D view: the editor's tool row (modes, contour, snap), a row of
 * texture controls (Fit, Face, 1:1, Labels, Loupe, Point set, All) and the {@link TexturePanel} of the
 * current session. The options outlive a session rebuilt on another photo.
 */
public final class TextureWorkspace extends JPanel {
    private final JPanel toolRow = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 2));
    private final JButton fit = new JButton("Fit"), face = new JButton("Face"), actual = new JButton("1:1"), all = new JButton("All");
    private final JCheckBox labels = new JCheckBox("Labels", true), loupe = new JCheckBox("Loupe", true);
    private final JToggleButton pointSet = new JToggleButton("Point set");
    private final JLabel empty = new JLabel("Open a head and a photo to place points.", SwingConstants.CENTER);
    private TexturePanel panel;
    private EditController controller;
    private AnchorSuggester suggester = AnchorSuggester.NONE;
    private boolean alignPending;

    public TextureWorkspace() {
        super(new BorderLayout());
        JPanel viewRow = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 2));
        fit.setToolTipText("Show the whole texture (also: double right-click)");
        face.setToolTipText("Show the texture points with a margin (the face)");
        face.setName("texture.face");
        actual.setToolTipText("One texture pixel per screen pixel, about the selected point");
        labels.setToolTipText("Show the points' numbers");
        loupe.setToolTipText("Magnify the selected point's neighbourhood in the corner");
        pointSet.setToolTipText("<html>The points as a whole: drag a point to move the selection, Shift+drag scales, Ctrl+drag rotates;"
                + "<br>drag the L, R, M anchors onto the eyes and mouth to align the set to a new photo;"
                + "<br>drag on empty space to select with a band, click empty space to select all</html>");
        all.setToolTipText("Select every point (Point set)");
        fit.setName("texture.fit");
        actual.setName("texture.actual");
        labels.setName("texture.labels");
        loupe.setName("texture.loupe");
        pointSet.setName("texture.pointSet");
        all.setName("texture.all");
        for (JComponent c : new JComponent[] {fit, face, actual, labels, loupe, pointSet, all}) {
            c.putClientProperty("JComponent.minimumWidth", 0);
            if (c instanceof javax.swing.AbstractButton b) b.setMargin(new java.awt.Insets(2, 6, 2, 6));
            viewRow.add(c);
        }
        fit.addActionListener(e -> { if (panel != null) panel.fit(); });
        face.addActionListener(e -> { if (panel != null) panel.fitPoints(); });
        actual.addActionListener(e -> { if (panel != null) panel.actualSize(); });
        labels.addActionListener(e -> { if (panel != null) panel.setLabels(labels.isSelected()); });
        loupe.addActionListener(e -> { if (panel != null) panel.setLoupe(loupe.isSelected()); });
        pointSet.addActionListener(e -> setPointSet(pointSet.isSelected()));
        all.addActionListener(e -> {
            if (controller == null) return;
            if (!pointSet.isSelected()) setPointSet(true);
            if (controller.textureState() instanceof PointSetState s) s.selectAll();
        });
        JPanel rows = new JPanel(new GridLayout(2, 1));
        rows.add(toolRow);
        rows.add(viewRow);
        add(rows, BorderLayout.NORTH);
        add(empty, BorderLayout.CENTER);
        setControlsEnabled(false);
    }

    /**
     * Fills the tool row for a session's controller: the mode buttons (returned; {@code setMode} runs on a
     * press), the contour box (where added points go) and Snap.
     */
    Map<EditMode, JToggleButton> installTools(EditController c, Consumer<EditMode> setMode) {
        toolRow.removeAll();
        Map<EditMode, JToggleButton> buttons = new EnumMap<>(EditMode.class);
        ButtonGroup group = new ButtonGroup();
        for (EditMode m : EditMode.values()) {
            JToggleButton b = new JToggleButton(m.label());
            b.setName("mode." + m.name().toLowerCase(Locale.ROOT));
            b.setToolTipText(modeTip(m));
            b.addActionListener(e -> setMode.accept(m));
            group.add(b);
            toolRow.add(b);
            buttons.put(m, b);
        }
        buttons.get(EditMode.VIEW).setSelected(true);
        JComboBox<Object> contour = new JComboBox<>(new Object[] {"(no contour)", FeatureContour.Name.MOUTH_INNER,
            FeatureContour.Name.MOUTH_OUTER,
            FeatureContour.Name.LEFT_EYE, FeatureContour.Name.RIGHT_EYE, FeatureContour.Name.FACE_BORDER});
        contour.setToolTipText("Points added go to this contour, after the selected point");
        contour.addActionListener(e -> c.setActiveContour(contour.getSelectedItem() instanceof FeatureContour.Name n ? n : null));
        toolRow.add(contour);
        JCheckBox snap = new JCheckBox("Snap");
        snap.setToolTipText("Mesh points snap to the nearest vertex");
        snap.addActionListener(e -> c.picker().setSnapping(snap.isSelected()));
        toolRow.add(snap);
        return buttons;
    }

    /** Who suggests where the anchors go on a new photo (a face detector); {@link AnchorSuggester#NONE} by default. */
    public void setAnchorSuggester(AnchorSuggester s) { suggester = s == null ? AnchorSuggester.NONE : s; }

    /**
     * Another photo was opened while the project has points: the next session opens with the Point set tool on
     * (the anchors ready to drag onto the eyes and mouth), or with the suggester's anchors applied as one
     * undoable edit. Returns the line that offers it.
     */
    public String offerAlignment() {
        alignPending = true;
        return "drag the L, R, M anchors of the Point set onto the eyes and mouth to align the points (Point set off: keep them)";
    }

    /** The panel of the current session, or null. */
    public TexturePanel panel() { return panel; }

    /** Whether the Point set tool is on. */
    public boolean pointSetOn() { return pointSet.isSelected(); }

    /** Shows a session's texture panel with the workspace's options. */
    void show(TexturePanel p, EditController c) {
        removeCenter();
        panel = p;
        controller = c;
        p.setLabels(labels.isSelected());
        p.setLoupe(loupe.isSelected());
        add(p, BorderLayout.CENTER);
        setControlsEnabled(true);
        if (alignPending) {
            alignPending = false;
            setPointSet(true);
            PointSetState s = (PointSetState) c.textureState();
            double[] anchors = s.anchors();
            if (anchors != null && p.image() != null) {
                suggester.anchorsFor(p.image(), anchors).ifPresent(a -> s.moveAnchorsTo(a, "Align point set to the face"));
            }
        } else if (pointSet.isSelected()) {
            setPointSet(true);
        }
        revalidate();
        repaint();
    }

    /** No session: the placeholder, controls disabled. */
    void clear() {
        removeCenter();
        panel = null;
        controller = null;
        toolRow.removeAll();
        add(empty, BorderLayout.CENTER);
        setControlsEnabled(false);
        revalidate();
        repaint();
    }

    /** Turns the Point set tool on or off (the button follows). */
    public void setPointSet(boolean on) {
        pointSet.setSelected(on);
        if (controller == null) return;
        controller.textureState().escape();
        controller.setTextureState(on ? new PointSetState(controller) : new PickTexturePointState(controller));
        controller.changed();
    }

    private void removeCenter() {
        remove(empty);
        if (panel != null) remove(panel);
    }

    private void setControlsEnabled(boolean on) {
        for (JComponent c : new JComponent[] {fit, face, actual, labels, loupe, pointSet, all}) c.setEnabled(on);
    }

    /** What a left click does in each mode, for the mode buttons' tooltips. */
    static String modeTip(EditMode m) {
        return switch (m) {
            case VIEW -> "View: dragging on the head turns it; nothing is edited";
            case POINTS -> "Points: click the head, then the photo, to add a point pair; drag points to move them";
            case TEMPLATE -> "Template: drag a mouth or eye curve on the head (" + DepthModifier.current().label()
                    + "+drag: depth h, Shift+drag: width L)";
            default -> null;
        };
    }
}
