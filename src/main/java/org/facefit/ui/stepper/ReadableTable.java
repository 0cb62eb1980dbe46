package org.facefit.ui.stepper;

import java.awt.Component;
import java.awt.event.MouseEvent;
import javax.swing.JTable;
import javax.swing.table.DefaultTableModel;
import javax.swing.table.JTableHeader;
import javax.swing.table.TableCellRenderer;
import javax.swing.table.TableColumn;

/**
 * A stage's numbers: every column as wide as its header and widest value (up to {@link #MAX_WIDTH};
 * wider values and every header show whole in a tooltip), columns resizable by dragging the header,
 * scrolled sideways rather than squeezed.
 */
public final class ReadableTable extends JTable {
    /** A column never starts wider than this (pixels); the tooltip shows the rest. */
    public static final int MAX_WIDTH = 260;
    /** Rows looked at to size a column (the tables of a stage can have thousands). */
    static final int ROWS_MEASURED = 200;

    public ReadableTable(DefaultTableModel model) {
        super(model);
        setAutoResizeMode(AUTO_RESIZE_OFF);
        getTableHeader().setReorderingAllowed(false);
    }

    /** After the table rebuilt its columns for new data, sizes them. */
    @Override
    public void tableChanged(javax.swing.event.TableModelEvent e) {
        super.tableChanged(e);
        if (e == null || e.getFirstRow() == javax.swing.event.TableModelEvent.HEADER_ROW) fitColumns();
    }

    @Override
    protected JTableHeader createDefaultTableHeader() {
        return new JTableHeader(columnModel) {
            @Override
            public String getToolTipText(MouseEvent e) {
                int c = columnAtPoint(e.getPoint());
                return c < 0 ? null : String.valueOf(getColumnModel().getColumn(c).getHeaderValue());
            }
        };
    }

    @Override
    public String getToolTipText(MouseEvent e) {
        int r = rowAtPoint(e.getPoint()), c = columnAtPoint(e.getPoint());
        if (r < 0 || c < 0) return null;
        Object v = getValueAt(r, c);
        return getColumnName(c) + " = " + v;
    }

    /** Sizes every column to its header and its widest value among the first {@link #ROWS_MEASURED} rows. */
    public void fitColumns() {
        if (getTableHeader() == null) return; // during construction
        for (int c = 0; c < getColumnModel().getColumnCount(); c++) {
            TableColumn col = getColumnModel().getColumn(c);
            TableCellRenderer hr = col.getHeaderRenderer() != null ? col.getHeaderRenderer() : getTableHeader().getDefaultRenderer();
            Component h = hr.getTableCellRendererComponent(this, col.getHeaderValue(), false, false, -1, c);
            int w = h.getPreferredSize().width;
            for (int r = 0; r < Math.min(getRowCount(), ROWS_MEASURED); r++) {
                Component cell = prepareRenderer(getCellRenderer(r, c), r, c);
                w = Math.max(w, cell.getPreferredSize().width);
            }
            col.setPreferredWidth(Math.min(MAX_WIDTH, w + 2 * getIntercellSpacing().width + 12));
        }
    }
}
