package org.facefit.teach;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import org.facefit.quality.MappingQuality;

/**
 * The numbers of one stage as a table (header + rows of strings), for the CSV export and the
 * stepper's table. Numbers are written with
 * {@link Double#toString} (shortest exact form, locale-free), so a re-read reproduces them.
 */
public record StageTable(List<String> header, List<List<String>> rows) {

    /** The table of a stage. */
    public static StageTable of(Stage stage, TeachData d) {
        List<List<String>> rows = new ArrayList<>();
        return switch (stage) {
            case FEATURES -> {
                for (TeachData.Feature f : d.features()) {
                    rows.add(row(f.id(), f.name(), f.vertex(), f.x(), f.y(), f.z(), f.texX(), f.texY()));
                }
                yield new StageTable(List.of("id", "name", "vertex", "x", "y", "z", "tex_x", "tex_y"), rows);
            }
            case CONTOURS -> {
                for (TeachData.Contour c : d.contours()) {
                    Set<Integer> feat = new HashSet<>();
                    for (int i : c.featureIndex()) feat.add(i);
                    for (int k = 0; k < c.size(); k++) {
                        rows.add(row(c.name(), k, c.vertices()[k], c.arcLength()[k], c.texturePx()[2 * k], c.texturePx()[2 * k + 1],
                                feat.contains(k) ? 1 : 0));
                    }
                }
                yield new StageTable(List.of("contour", "k", "vertex", "arc_length", "tex_x", "tex_y", "is_feature"), rows);
            }
            case FLATTENED -> {
                Set<Integer> border = new HashSet<>();
                for (int v : d.border().vertices()) border.add(v);
                for (int v : d.regionVertices()) rows.add(row(v, d.flatUV()[2 * v], d.flatUV()[2 * v + 1], border.contains(v) ? 1 : 0));
                yield new StageTable(List.of("vertex", "flat_x", "flat_y", "on_border"), rows);
            }
            case WEIGHTS -> {
                TeachData.VertexWeights w = d.weights();
                for (int j = 0; j < w.ring().length; j++) {
                    int n = w.ring()[j];
                    rows.add(row(w.vertex(), j, n, w.angles()[j], w.lengths()[j], w.w()[j], w.lambda()[j],
                            d.flatUV()[2 * n], d.flatUV()[2 * n + 1]));
                }
                yield new StageTable(List.of("vertex", "j", "neighbour", "alpha_j_rad", "length", "w_ij", "lambda_ij", "flat_x", "flat_y"),
                        rows);
            }
            case TRANSFER -> {
                TeachData.Transfer t = d.transfer();
                int loop = 0;
                for (int p = 0; p < t.polygonSize(); p++) {
                    while (p >= t.loopStarts()[loop + 1]) loop++;
                    rows.add(row(p, loop, t.polygonVertices()[p], t.flatPolygon()[2 * p], t.flatPolygon()[2 * p + 1], t.mu()[p],
                            t.texPolygon()[2 * p], t.texPolygon()[2 * p + 1]));
                }
                yield new StageTable(List.of("p", "loop", "vertex", "flat_x", "flat_y", "mu_p", "tex_u", "tex_v"), rows);
            }
            case UVS -> {
                for (int v : d.regionVertices()) rows.add(row(v, d.uv()[2 * v], d.uv()[2 * v + 1]));
                yield new StageTable(List.of("vertex", "u", "v"), rows);
            }
            case TEXTURED -> {
                MappingQuality q = d.quality();
                double[] l2 = q.triangleStretchL2(), li = q.triangleStretchLInf(), an = q.triangleAngleDistortion();
                boolean[] fl = q.triangleFlipped();
                int[] rt = d.regionTriangles();
                for (int k = 0; k < rt.length; k++) rows.add(row(rt[k], l2[k], li[k], an[k], fl[k] ? 1 : 0));
                yield new StageTable(List.of("triangle", "stretch_l2", "stretch_linf", "angle_distortion", "flipped"), rows);
            }
            case TEMPLATE -> {
                for (TeachData.TemplateFit t : d.templates()) {
                    for (int i = 0; i < t.parameters().size(); i++) {
                        rows.add(row(t.name(), t.parameters().get(i), t.values()[i], t.rms(), t.max()));
                    }
                }
                yield new StageTable(List.of("template", "parameter", "value", "fit_rms", "fit_max"), rows);
            }
            case REMAP -> {
                TeachData.Remap m = d.remap();
                if (m != null) {
                    MappingQuality a = d.quality(), b = m.qualityAfter();
                    int moved = 0;
                    for (int i = 0; i < d.positions().length; i++) if (d.positions()[i] != m.positionsAfter()[i]) { moved++; }
                    // which drag this is: the project's own (before = fitted, after = the project) or the demo
                    rows.add(row("source", "fitted", m.demo() ? "demo" : "project"));
                    for (TeachData.Change c : m.changes()) rows.add(row(c.template() + "." + c.parameter(), c.before(), c.after()));
                    rows.add(row("moved_coordinates", 0, moved));
                    rows.add(row("face_feature_error_mean_px", a.featureErrorMeanPx(), b.featureErrorMeanPx()));
                    rows.add(row("face_feature_error_max_px", a.featureErrorMaxPx(), b.featureErrorMaxPx()));
                    rows.add(row("face_flipped", a.flippedTriangles(), b.flippedTriangles()));
                    rows.add(row("face_degenerate", a.degenerateTriangles(), b.degenerateTriangles()));
                    rows.add(row("face_stretch_l2", a.stretchL2(), b.stretchL2()));
                    rows.add(row("face_stretch_linf", a.stretchLInf(), b.stretchLInf()));
                    rows.add(row("face_angle_distortion_mean", a.angleDistortionMean(), b.angleDistortionMean()));
                    rows.add(row("face_angle_distortion_max", a.angleDistortionMax(), b.angleDistortionMax()));
                }
                yield new StageTable(List.of("quantity", "before", "after"), rows);
            }
        };
    }

    /** The table as CSV text (RFC 4180 quoting where needed, LF line ends). */
    public String toCsv() {
        StringBuilder sb = new StringBuilder();
        line(sb, header);
        for (List<String> r : rows) line(sb, r);
        return sb.toString();
    }

    private static void line(StringBuilder sb, List<String> cells) {
        for (int i = 0; i < cells.size(); i++) {
            if (i > 0) sb.append(',');
            String c = cells.get(i);
            if (c.contains(",") || c.contains("\"") || c.contains("\n")) sb.append('"').append(c.replace("\"", "\"\"")).append('"');
            else sb.append(c);
        }
        sb.append('\n');
    }

    private static List<String> row(Object... cells) {
        List<String> r = new ArrayList<>(cells.length);
        for (Object o : cells) r.add(o instanceof Double x ? Double.toString(x) : String.valueOf(o));
        return r;
    }

}
