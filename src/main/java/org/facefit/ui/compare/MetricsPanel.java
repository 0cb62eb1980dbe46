package org.facefit.ui.compare;


import javax.swing.JLabel;

import org.facefit.quality.MappingQuality;

/**
 * The numbers of one or two mappings (feature error, flips, degenerate, stretch, distortion) as an HTML
 * table, over the face region (the triangles inside the face border) only: {@code map}'s summary line
 * and metrics.json give the whole head as well, which is why their numbers differ.
 */
public final class MetricsPanel extends JLabel {
    private MappingQuality without, with;

    public MetricsPanel() {
        setVerticalAlignment(TOP);
    }

    /** Shows both mappings (either may be null). */
    public void show(MappingQuality withoutTemplates, MappingQuality withTemplates) {
        without = withoutTemplates;
        with = withTemplates;
        setText(html(without, with));
    }

    public MappingQuality without() { return without; }
    public MappingQuality with() { return with; }

    static String html(MappingQuality a, MappingQuality b) {
        StringBuilder sb = new StringBuilder("<html><table cellpadding=2><tr><th align=left>face region only</th>"
                + "<th>without templates</th><th>with templates</th></tr>");
        row(sb, "feature error mean (px)", a == null ? null : a.featureErrorMeanPx(), b == null ? null : b.featureErrorMeanPx());
        row(sb, "feature error max (px)", a == null ? null : a.featureErrorMaxPx(), b == null ? null : b.featureErrorMaxPx());
        row(sb, "flipped triangles", a == null ? null : (double) a.flippedTriangles(), b == null ? null : (double) b.flippedTriangles());
        row(sb, "degenerate triangles", a == null ? null : (double) a.degenerateTriangles(),
                b == null ? null : (double) b.degenerateTriangles());
        row(sb, "stretch L2", a == null ? null : a.stretchL2(), b == null ? null : b.stretchL2());
        row(sb, "stretch L∞", a == null ? null : a.stretchLInf(), b == null ? null : b.stretchLInf());
        row(sb, "angle distortion mean", a == null ? null : a.angleDistortionMean(), b == null ? null : b.angleDistortionMean());
        row(sb, "angle distortion max", a == null ? null : a.angleDistortionMax(), b == null ? null : b.angleDistortionMax());
        return sb.append("</table><i>Over the triangles inside the face border; the rest of the head is not counted "
                + "(map's summary: face and whole head).</i></html>").toString();
    }

    private static void row(StringBuilder sb, String name, Double a, Double b) {
        sb.append("<tr><td>").append(name).append("</td><td align=right>").append(cell(a))
                .append("</td><td align=right>").append(cell(b)).append("</td></tr>");
    }

    private static String cell(Double x) {
        if (x == null) return "–";
        if (x == Math.rint(x) && Math.abs(x) < 1e9) return Long.toString(x.longValue());
        return ColorLegend.format(x);
    }

}
