package org.facefit.teach.space;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.facefit.anthropometry.AnthropometryReport;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.PcaSpace;
import org.facefit.teach.StageTable;

/**
 * The numbers of each face-space stage as a {@link StageTable} (for CSV export and a table view):
 * curve vertices, the population's global coefficients, the global modes' variances, the regions'
 * spaces, the landmarks on the mean face and the proportions of the mean face.
 */
public final class FaceSpaceTables {
    /** Global coefficients listed per population face. */
    static final int COEFFICIENTS = 3;

    private FaceSpaceTables() {
    }

    /** The table of a stage. */
    public static StageTable of(FaceSpaceStage stage, FaceSpaceLesson l) {
        List<List<String>> rows = new ArrayList<>();
        double[] mean = l.space().meanFace();
        PcaSpace g = l.space().global();
        return switch (stage) {
            case CURVES -> {
                for (ContourCurve c : ContourCurve.values()) {
                    int[] vs = l.reference().curve(c);
                    for (int k = 0; k < vs.length; k++) rows.add(row(c.name(), k, vs[k], mean[3 * vs[k]], mean[3 * vs[k] + 1],
                            mean[3 * vs[k] + 2]));
                }
                yield new StageTable(List.of("curve", "k", "vertex", "x", "y", "z"), rows);
            }
            case POPULATION -> {
                int n = Math.min(COEFFICIENTS, g.modeCount());
                for (int i = 0; i < l.faces().size(); i++) {
                    double[] c = g.project(l.faces().get(i));
                    double[] err = g.reconstructionError(l.faces().get(i));
                    List<Object> r = new ArrayList<>(List.of(i));
                    for (int k = 0; k < n; k++) r.add(c[k] / Math.sqrt(g.variance(k)));
                    r.add(err[0]);
                    r.add(err[1]);
                    rows.add(row(r.toArray()));
                }
                List<String> header = new ArrayList<>(List.of("face"));
                for (int k = 0; k < n; k++) header.add("c" + (k + 1) + "_sd");
                header.add("rms_error");
                header.add("max_error");
                yield new StageTable(header, rows);
            }
            case MODES -> {
                for (int i = 0; i < g.modeCount(); i++) {
                    rows.add(row(i + 1, g.variance(i), Math.sqrt(g.variance(i)), g.variance(i) / g.totalVariance(), g.explained(i + 1)));
                }
                yield new StageTable(List.of("mode", "variance", "sd", "share", "cumulative"), rows);
            }
            case REGIONS -> {
                for (FaceRegion r : FaceRegion.values()) {
                    PcaSpace s = l.space().region(r);
                    rows.add(row(r.name(), s.vertexCount(), s.modeCount(), s.totalVariance(),
                            s.modeCount() > 0 ? s.variance(0) / s.totalVariance() : 0.0, s.explained(s.modeCount())));
                }
                yield new StageTable(List.of("region", "vertices", "modes", "total_variance", "mode1_share", "explained"), rows);
            }
            case LANDMARKS -> {
                for (Map.Entry<String, Integer> e : l.landmarks().entrySet()) {
                    int v = e.getValue();
                    rows.add(row(e.getKey(), v, mean[3 * v], mean[3 * v + 1], mean[3 * v + 2]));
                }
                yield new StageTable(List.of("landmark", "vertex", "x", "y", "z"), rows);
            }
            case PROPORTION -> {
                for (AnthropometryReport.ProportionValue p : l.mean().proportions()) {
                    rows.add(row(p.proportion().id(), p.proportion().numerator(), p.proportion().denominator(), p.value(),
                            p.proportion().mean(), p.sd(), p.sdEstimated() ? 1 : 0, p.z(),
                            p.proportion().id().equals(l.proportion()) ? 1 : 0));
                }
                yield new StageTable(List.of("proportion", "numerator", "denominator", "value", "norm", "sd", "sd_estimated", "z",
                        "shown"), rows);
            }
        };
    }

    private static List<String> row(Object... cells) {
        List<String> r = new ArrayList<>(cells.length);
        for (Object o : cells) r.add(o instanceof Double x ? Double.toString(x) : String.valueOf(o));
        return r;
    }
}
