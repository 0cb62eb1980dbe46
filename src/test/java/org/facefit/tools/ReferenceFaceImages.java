package org.facefit.tools;

import java.awt.Color;
import java.awt.Graphics2D;
import java.nio.file.Files;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.FaceRegion;
import org.facefit.mesh.Mesh;

/** The check images of {@link ReferenceFaceBuilder}: the reference face's contour curves, landmarks and regions. */
final class ReferenceFaceImages {
    static final Color[] CURVE_COLORS = {new Color(0, 120, 255), new Color(0, 160, 80), new Color(150, 90, 0), new Color(150, 90, 0),
        new Color(220, 0, 160), new Color(255, 120, 0), new Color(230, 40, 40), new Color(120, 0, 200)};
    static final Color[] REGION_COLORS = {new Color(0, 120, 255), new Color(150, 90, 0), new Color(220, 0, 160), new Color(230, 40, 40),
        new Color(0, 170, 80), new Color(255, 160, 0), new Color(0, 180, 200), new Color(120, 0, 200)};

    private ReferenceFaceImages() {
    }

    /** The curves and landmarks (front, side, mouth and nose, eye) and the regions (front, side), into docs/images. */
    static void write(Mesh head, Map<String, Integer> lm, EnumMap<ContourCurve, int[]> curves, EnumMap<FaceRegion, int[]> regs)
            throws Exception {
        Files.createDirectories(ReferenceFaceBuilder.IMAGES);
        record Win(String name, HeadViews.View view, double cx, double cy, double half) { }
        for (Win w : List.of(new Win("front", HeadViews.View.FRONT, 0, 7.1, 1.1), new Win("side", HeadViews.View.SIDE_RIGHT, 0.75, 7.1,
                1.1),
                new Win("mouth-nose", HeadViews.View.FRONT, 0, 6.78, 0.35), new Win("eye", HeadViews.View.FRONT, -0.3, 7.38, 0.3))) {
            HeadViews hv = new HeadViews(head, w.view(), 1000, 1000, w.cx(), w.cy(), w.half());
            int i = 0;
            for (Map.Entry<ContourCurve, int[]> e : curves.entrySet()) hv.drawLoop(e.getValue(), e.getKey().closed(), CURVE_COLORS[i++]);
            hv.mark(lm, Color.RED, true);
            hv.caption("reference face: 8 contour curves and " + lm.size() + " landmarks (" + w.name() + ")");
            hv.write(ReferenceFaceBuilder.IMAGES.resolve("facespace-curves-" + w.name() + ".png"));
        }
        for (Win w : List.of(new Win("front", HeadViews.View.FRONT, 0, 7.1, 1.1), new Win("side", HeadViews.View.SIDE_RIGHT, 0.75, 7.1,
                1.1))) {
            HeadViews hv = new HeadViews(head, w.view(), 1000, 1000, w.cx(), w.cy(), w.half());
            Graphics2D g = hv.image().createGraphics();
            int i = 0;
            for (Map.Entry<FaceRegion, int[]> e : regs.entrySet()) {
                g.setColor(REGION_COLORS[i++]);
                for (int v : e.getValue()) if (hv.visible(v)) g.fillOval((int) hv.px(v) - 4, (int) hv.py(v) - 4, 8, 8);
            }
            i = 0;
            for (FaceRegion r : regs.keySet()) {
                g.setColor(REGION_COLORS[i]);
                g.fillRect(10, 10 + 22 * i, 16, 16);
                g.setColor(Color.BLACK);
                g.drawString(r.name(), 32, 23 + 22 * i);
                i++;
            }
            g.dispose();
            hv.caption("reference face: the regions of the two-level PCA (" + w.name() + ")");
            hv.write(ReferenceFaceBuilder.IMAGES.resolve("facespace-regions-" + w.name() + ".png"));
        }
    }
}
