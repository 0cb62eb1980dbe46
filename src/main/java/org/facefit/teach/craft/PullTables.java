package org.facefit.teach.craft;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.facefit.craft.AnthropometricTargets;
import org.facefit.craft.PullMode;
import org.facefit.craft.PullStages;
import org.facefit.teach.StageTable;

/**
 * The numbers of each {@link PullStage} of one pull as a {@link StageTable} (the stepper's table and
 * its CSV export): the SOI's vertices with their peeling weights and targets, the solve's residual at
 * each target, the FAE terms with their targets and how far each landmark is from it before and after,
 * and per mode the change it makes. Lengths in millimetres, positions in mesh units. Headless.
 */
public final class PullTables {
    /** The reference head is in decimetres: millimetres per mesh unit. */
    public static final double MM_PER_UNIT = 100;
    /** A vertex counts as moved by a mode when it moved more than this (mm). */
    public static final double MOVED_MM = 0.1;

    private PullTables() {
    }

    /** The mode a stage shows, or null for the stages before the rectification. */
    public static PullMode modeOf(PullStage s) {
        return switch (s) {
            case WORKING_REGION -> PullMode.WORKING_REGION;
            case REGIONAL -> PullMode.REGIONAL;
            case GLOBAL -> PullMode.GLOBAL;
            default -> null;
        };
    }

    /** The table of stage {@code s} for the pull {@code p}. */
    public static StageTable of(PullStage s, PullStages p) {
        List<List<String>> rows = new ArrayList<>();
        double[] before = p.before(), t = p.targets(), solved = p.byMode().get(PullMode.NONE);
        switch (s) {
            case SOI -> {
                for (int i = 0; i < p.constrained().length; i++) {
                    int v = p.constrained()[i];
                    rows.add(row(v, v == p.handle().vertex() ? "grabbed" : "segment", p.peel()[i], before[3 * v], before[3 * v + 1],
                            before[3 * v + 2], t[3 * i], t[3 * i + 1], t[3 * i + 2]));
                }
                return new StageTable(List.of("vertex", "role", "peel_weight", "x", "y", "z", "target_x", "target_y", "target_z"), rows);
            }
            case SOLVE -> {
                for (int i = 0; i < p.constrained().length; i++) {
                    int v = p.constrained()[i];
                    rows.add(row(v, t[3 * i], t[3 * i + 1], t[3 * i + 2], solved[3 * v], solved[3 * v + 1], solved[3 * v + 2],
                            mm(distance(solved, v, t, i))));
                }
                return new StageTable(List.of("vertex", "target_x", "target_y", "target_z", "solved_x", "solved_y", "solved_z",
                        "off_target_mm"), rows);
            }
            case FAE -> {
                double[] ft = p.faeTargets();
                for (int k = 0; k < p.faeTerms().size(); k++) {
                    AnthropometricTargets.Term term = p.faeTerms().get(k);
                    int v = term.vertex();
                    rows.add(row(term.proportion(), term.landmark(), v, term.coVertex(), term.norm(), term.relativeWeight(), ft[3 * k],
                            ft[3 * k + 1], ft[3 * k + 2], mm(distance(before, v, ft, k)), mm(distance(solved, v, ft, k))));
                }
                return new StageTable(List.of("proportion", "landmark", "vertex", "co_vertex", "norm", "relative_weight", "target_x",
                        "target_y", "target_z", "before_to_target_mm", "solved_to_target_mm"), rows);
            }
            case WORKING_REGION, REGIONAL, GLOBAL -> {
                PullMode m = modeOf(s);
                if (p.byMode().containsKey(m)) rows.add(modeRow(p, m));
                return new StageTable(MODE_HEADER, rows);
            }
            case COMPARE -> {
                for (PullMode m : p.byMode().keySet()) rows.add(modeRow(p, m));
                return new StageTable(MODE_HEADER, rows);
            }
            default -> throw new IllegalArgumentException(s.name());
        }
    }

    private static final List<String> MODE_HEADER = List.of("mode", "region", "grabbed_x", "grabbed_y", "grabbed_z",
            "grabbed_off_target_mm", "largest_change_mm", "mean_change_mm", "moved_vertices", "largest_from_solve_mm");

    private static List<String> modeRow(PullStages p, PullMode m) {
        double[] x = p.byMode().get(m), before = p.before(), solved = p.byMode().get(PullMode.NONE);
        int g = p.handle().vertex(), n = before.length / 3, moved = 0;
        double worst = 0, sum = 0, fromSolve = 0;
        for (int v = 0; v < n; v++) {
            double d = distance(x, v, before, v);
            worst = Math.max(worst, d);
            sum += d;
            if (mm(d) > MOVED_MM) moved++;
            fromSolve = Math.max(fromSolve, distance(x, v, solved, v));
        }
        int gi = indexOf(p.constrained(), g);
        double off = gi < 0 ? Double.NaN : mm(distance(x, g, p.targets(), gi));
        String region = p.region() == null ? "" : p.region().name().toLowerCase(Locale.ROOT);
        return row(m.id(), region, x[3 * g], x[3 * g + 1], x[3 * g + 2], off, mm(worst), mm(sum / n), moved, mm(fromSolve));
    }

    /** The largest change of any vertex from the face before the pull (mesh units) in mode {@code m}. */
    public static double largestChange(PullStages p, PullMode m) {
        double worst = 0;
        double[] x = p.byMode().get(m);
        for (int v = 0; v < x.length / 3; v++) worst = Math.max(worst, distance(x, v, p.before(), v));
        return worst;
    }

    static int indexOf(int[] a, int v) {
        for (int i = 0; i < a.length; i++) if (a[i] == v) return i;
        return -1;
    }

    /** Distance between point a of {@code pa} and point b of {@code pb} (x y z packed). */
    static double distance(double[] pa, int a, double[] pb, int b) {
        double dx = pa[3 * a] - pb[3 * b], dy = pa[3 * a + 1] - pb[3 * b + 1], dz = pa[3 * a + 2] - pb[3 * b + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    private static double mm(double units) { return units * MM_PER_UNIT; }

    private static List<String> row(Object... cells) {
        List<String> r = new ArrayList<>(cells.length);
        for (Object c : cells) r.add(String.valueOf(c));
        return r;
    }
}
