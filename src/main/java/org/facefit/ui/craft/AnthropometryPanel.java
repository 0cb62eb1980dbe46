package org.facefit.ui.craft;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.Dimension;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTable;
import javax.swing.table.DefaultTableCellRenderer;
import org.facefit.anthropometry.AnthropometryReport;

/**
 * Craft mode's anthropometry panel: the measurements and proportions of the crafted face with their
 * z-scores ({@link AnthropometryRows}); rows beyond ±2 SD are drawn on a red ground, and a line above
 * says how many there are.
 */
final class AnthropometryPanel extends JPanel {
    static final Color OUT_OF_NORM = new Color(0xF6C4C4);
    private final AnthropometryRows rows = new AnthropometryRows();
    private final JTable table = new JTable(rows);
    private final JLabel summary = new JLabel("Anthropometry");

    AnthropometryPanel() {
        super(new BorderLayout());
        table.setName("craft.anthropometry");
        table.setToolTipText("Measurements (M) and proportions (P) of the crafted face against the norms (Weinberg 2016, female);"
                + " red: beyond ±2 SD, its landmarks are marked red on the face");
        table.setFillsViewportHeight(true);
        table.setAutoCreateRowSorter(true);
        int[] widths = {16, 80, 55, 115, 48};
        for (int c = 0; c < widths.length; c++) table.getColumnModel().getColumn(c).setPreferredWidth(widths[c]);
        table.setDefaultRenderer(Object.class, new DefaultTableCellRenderer() {
            @Override
            public Component getTableCellRendererComponent(JTable t, Object v, boolean sel, boolean focus, int row, int col) {
                Component c = super.getTableCellRendererComponent(t, v, sel, focus, row, col);
                if (!sel) {
                    boolean out = rows.row(t.convertRowIndexToModel(row)).outOfNorm();
                    c.setBackground(out ? OUT_OF_NORM : t.getBackground());
                }
                return c;
            }
        });
        summary.setName("craft.anthropometry.summary");
        summary.setToolTipText("How many measurements and proportions lie beyond ±2 standard deviations of the norm");
        JScrollPane scroll = new JScrollPane(table);
        scroll.setPreferredSize(new Dimension(CraftPanel.WIDTH, 300));
        add(summary, BorderLayout.NORTH);
        add(scroll, BorderLayout.CENTER);
    }

    void show(AnthropometryReport r) {
        rows.show(r);
        int[] n = rows.counts();
        summary.setText("Anthropometry: " + n[1] + " of " + n[0] + " beyond ±2 SD");
    }

    AnthropometryRows rows() { return rows; }
    JTable table() { return table; }
}
