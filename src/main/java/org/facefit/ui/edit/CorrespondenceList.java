package org.facefit.ui.edit;

import java.awt.Color;
import java.awt.Component;
import java.awt.Font;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JLabel;
import javax.swing.JTable;
import javax.swing.ListSelectionModel;
import javax.swing.table.AbstractTableModel;
import javax.swing.table.DefaultTableCellRenderer;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;

/**
 * The correspondences as a table (id, name, contour, mesh point, texture px, state); selecting a row selects the
 * correspondence. A point still where a suggestion put it ({@link SuggestionMarks}, the same state the views' dashed
 * rings show) has its name in italics and "suggested" in the state column; one moved since reads "corrected".
 */
public final class CorrespondenceList extends JTable {
    private final EditController controller;
    private final Model model = new Model();
    private boolean updating;

    public CorrespondenceList(EditController controller) {
        this.controller = controller;
        setModel(model);
        setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        setFillsViewportHeight(true);
        getColumnModel().getColumn(0).setCellRenderer(new IdRenderer());
        getColumnModel().getColumn(0).setPreferredWidth(40);
        getColumnModel().getColumn(1).setCellRenderer(new NameRenderer());
        getSelectionModel().addListSelectionListener(e -> {
            if (updating || e.getValueIsAdjusting()) return;
            int row = getSelectedRow();
            if (row >= 0) controller.select(model.rows.get(row).id());
        });
        controller.addListener(this::refresh);
        refresh();
    }

    /** Re-reads the correspondences and shows the controller's selection. */
    public void refresh() {
        updating = true;
        try {
            List<Correspondence> now = controller.model().correspondences().all();
            List<String> states = new ArrayList<>(now.size());
            for (Correspondence c : now) states.add(stateOf(c));
            if (!now.equals(model.rows) || !states.equals(model.states)) {
                model.rows = now;
                model.states = states;
                model.fireTableDataChanged();
            }
            int row = -1;
            for (int i = 0; i < model.rows.size(); i++) if (model.rows.get(i).id() == controller.selectedId()) row = i;
            if (row >= 0) {
                if (getSelectedRow() != row) {
                    setRowSelectionInterval(row, row);
                    scrollRectToVisible(getCellRect(row, 0, true));
                }
            } else {
                clearSelection();
            }
        } finally {
            updating = false;
        }
    }

    /** The contour a correspondence belongs to, or "". */
    String contourOf(int id) {
        StringBuilder b = new StringBuilder();
        for (FeatureContour c : controller.model().contours()) {
            if (c.ids().contains(id)) b.append(b.length() == 0 ? "" : ", ").append(c.name().name().toLowerCase().replace('_', ' '));
        }
        return b.toString();
    }

    /** "suggested", "corrected" or "" for a point the operator placed. */
    private String stateOf(Correspondence c) {
        SuggestionMarks m = controller.suggestions();
        return m.isSuggested(c) ? SUGGESTED : m.isCorrected(c) ? "corrected" : "";
    }

    /** Whether the row's point is still where its suggestion put it. */
    boolean isSuggestedRow(int row) {
        return SUGGESTED.equals(model.states.get(convertRowIndexToModel(row)));
    }

    private static final String SUGGESTED = "suggested";

    private final class Model extends AbstractTableModel {
        private final String[] columns = {"Id", "Name", "Contour", "Mesh point", "Texture px", "State"};
        List<Correspondence> rows = List.of();
        List<String> states = List.of();

        @Override public int getRowCount() { return rows.size(); }
        @Override public int getColumnCount() { return columns.length; }
        @Override public String getColumnName(int c) { return columns[c]; }

        @Override
        public Object getValueAt(int r, int col) {
            Correspondence c = rows.get(r);
            return switch (col) {
                case 0 -> c.id();
                case 1 -> c.name() == null ? "" : c.name();
                case 2 -> contourOf(c.id());
                case 3 -> describe(c.mesh());
                case 5 -> states.get(r);
                default -> String.format("%.2f, %.2f", c.texture().x(), c.texture().y());
            };
        }
    }

    static String describe(SurfacePoint p) {
        return p.isVertex() ? "vertex " + p.vertex() : String.format("tri %d (%.2f, %.2f, %.2f)", p.triangle(), p.b0(), p.b1(), p.b2());
    }

    /** The name in italics while the point is suggested and not yet looked at. */
    private final class NameRenderer extends DefaultTableCellRenderer {
        @Override
        public Component getTableCellRendererComponent(JTable t, Object v, boolean sel, boolean focus, int row, int col) {
            Component c = super.getTableCellRendererComponent(t, v, sel, focus, row, col);
            Font f = t.getFont();
            c.setFont(isSuggestedRow(row) ? f.deriveFont(Font.ITALIC) : f);
            return c;
        }
    }

    /** The id cell in the point's colour. */
    private static final class IdRenderer extends DefaultTableCellRenderer {
        @Override
        public Component getTableCellRendererComponent(JTable t, Object v, boolean sel, boolean focus, int row, int col) {
            JLabel l = (JLabel) super.getTableCellRendererComponent(t, v, sel, focus, row, col);
            int id = (Integer) v;
            l.setBackground(new Color(Palette.of(id)));
            l.setForeground(Color.BLACK);
            return l;
        }
    }
}
