package org.facefit.ui.edit;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.GridLayout;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JToggleButton;
import javax.swing.SwingConstants;

/**
 * The texture workspace beside the 3D view: the editor's tool row (modes, contour, snap), a row of
 * texture controls (Fit, 1:1, Labels, Loupe, Point set, All) and the {@link TexturePanel} of the
 * current session. The options outlive a session rebuilt on another photo.
 */
public final class TextureWorkspace extends JPanel {
    private final JPanel toolRow = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 2));
    private final JButton fit = new JButton("Fit"), actual = new JButton("1:1"), all = new JButton("All");
    private final JCheckBox labels = new JCheckBox("Labels", true), loupe = new JCheckBox("Loupe", true);
    private final JToggleButton pointSet = new JToggleButton("Point set");
    private final JLabel empty = new JLabel("Open a head and a photo to place points.", SwingConstants.CENTER);
    private TexturePanel panel;
    private EditController controller;

    public TextureWorkspace() {
        super(new BorderLayout());
        JPanel viewRow = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 2));
        fit.setToolTipText("Show the whole texture (also: double right-click)");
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
        for (JComponent c : new JComponent[] {fit, actual, labels, loupe, pointSet, all}) {
            c.putClientProperty("JComponent.minimumWidth", 0);
            if (c instanceof javax.swing.AbstractButton b) b.setMargin(new java.awt.Insets(2, 6, 2, 6));
            viewRow.add(c);
        }
        fit.addActionListener(e -> { if (panel != null) panel.fit(); });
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

    /** The row the editor puts its mode buttons, contour box and snap switch in. */
    public JPanel toolRow() { return toolRow; }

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
        if (pointSet.isSelected()) setPointSet(true);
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
        for (JComponent c : new JComponent[] {fit, actual, labels, loupe, pointSet, all}) c.setEnabled(on);
    }
}
