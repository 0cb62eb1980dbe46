package org.facefit.ui.craft;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import javax.swing.table.AbstractTableModel;
import org.facefit.anthropometry.AnthropometryReport;
import org.facefit.anthropometry.Measurement;

/**
 * The anthropometry panel's table: one row per measurement and per proportion of the norm set with
 * the value on the crafted face, the norm (mean ± SD) and the z-score; |z| &gt; {@value #LIMIT} counts
 * as out of norm (the panel highlights the row, the face marks its landmarks).
 */
final class AnthropometryRows extends AbstractTableModel {
    static final double LIMIT = 2;
    static final String[] COLUMNS = {"", "Name", "Value", "Norm", "z"};

    /** One row: kind "M" (measurement) or "P" (proportion). */
    record Row(String kind, String id, double value, String unit, double mean, double sd, double z, List<String> landmarks) {
        boolean outOfNorm() { return Math.abs(z) > LIMIT; }
    }

    private List<Row> rows = List.of();

    void show(AnthropometryReport r) {
        List<Row> out = new ArrayList<>();
        for (AnthropometryReport.MeasuredValue m : r.measurements()) {
            Measurement d = m.measurement();
            out.add(new Row("M", d.id(), m.value(), d.unit(), d.mean(), d.sd(), m.z(), d.landmarks()));
        }
        Map<String, Measurement> byId = r.set().byId();
        for (AnthropometryReport.ProportionValue p : r.proportions()) {
            List<String> lm = new ArrayList<>();
            for (String id : List.of(p.proportion().numerator(), p.proportion().denominator())) {
                Measurement d = byId.get(id);
                if (d != null) lm.addAll(d.landmarks());
            }
            out.add(new Row("P", p.proportion().id(), p.value(), "", p.proportion().mean(), p.sd(), p.z(), lm));
        }
        rows = out;
        fireTableDataChanged();
    }

    Row row(int i) { return rows.get(i); }

    /** How many rows have a z-score, and how many of them are beyond ±{@value #LIMIT}. */
    int[] counts() {
        int n = 0, out = 0;
        for (Row r : rows) {
            if (Double.isNaN(r.z())) continue;
            n++;
            if (r.outOfNorm()) out++;
        }
        return new int[] {n, out};
    }

    /** The landmark codes of every out-of-norm row. */
    Set<String> outOfNormLandmarks() {
        Set<String> s = new TreeSet<>();
        for (Row r : rows) if (r.outOfNorm()) s.addAll(r.landmarks());
        return s;
    }

    @Override
    public int getRowCount() { return rows.size(); }

    @Override
    public int getColumnCount() { return COLUMNS.length; }

    @Override
    public String getColumnName(int c) { return COLUMNS[c]; }

    @Override
    public Object getValueAt(int i, int c) {
        Row r = rows.get(i);
        return switch (c) {
            case 0 -> r.kind();
            case 1 -> r.id();
            case 2 -> Double.isNaN(r.value()) ? "—" : String.format(Locale.ROOT, r.kind().equals("P") ? "%.3f" : "%.1f", r.value());
            case 3 -> Double.isNaN(r.sd()) ? String.format(Locale.ROOT, "%.3g", r.mean())
                    : String.format(Locale.ROOT, r.kind().equals("P") ? "%.3f ± %.3f" : "%.1f ± %.1f %s", r.mean(), r.sd(), r.unit());
            default -> Double.isNaN(r.z()) ? "—" : String.format(Locale.ROOT, "%+.2f", r.z());
        };
    }
}
