package org.facefit.ui.teach;

import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;

import org.facefit.teach.Stage;
import org.facefit.teach.TeachData;
import org.facefit.teach.TeachPipeline;

/**
 * Draws one stage of the stepper with Java2D into a {@link BufferedImage} (the canvas and the PNG
 * export use the same picture): the caption line, then left/right panels (mesh vs texture, flattened
 * vs texture, before vs after) or one panel, painted by the stage's {@link StageView}
 * ({@link StageViews}). Also maps clicks in the flattened views back to vertices.
 */
public final class StagePainter {
    /** Height of the caption line above the panels. */
    private static final int CAPTION = 22;

    private final StageScene scene;

    public StagePainter(TeachData data) {
        this.scene = new StageScene(data);
    }

    /** The picture of a stage, {@code width} by {@code height} pixels. */
    public BufferedImage render(Stage stage, int width, int height) {
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
            g.setColor(StageDraw.BG);
            g.fillRect(0, 0, width, height);
            Rectangle left = new Rectangle(0, CAPTION, width / 2, height - CAPTION);
            Rectangle right = new Rectangle(width / 2, CAPTION, width - width / 2, height - CAPTION);
            Rectangle all = new Rectangle(0, CAPTION, width, height - CAPTION);
            StageViews.of(stage).paint(scene, g, img, new StageView.Panels(width, left, right, all));
        } finally {
            g.dispose();
        }
        return img;
    }

    /** Screen rectangle → data for clicks in the WEIGHTS/TRANSFER/FLATTENED views: the flattened vertex nearest a pixel. */
    public int pickFlatVertex(Stage stage, int width, int height, int px, int py, double maxPixels) {
        Rectangle r = stage == Stage.FLATTENED ? new Rectangle(0, CAPTION, width, height - CAPTION)
                : new Rectangle(0, CAPTION, width / 2, height - CAPTION);
        if (!r.contains(px, py)) return -1;
        TeachData d = scene.data();
        View2D v = scene.flatView(r);
        double[] f = scene.flatDraw();
        int best = -1;
        double bestD = maxPixels * maxPixels;
        for (int vi : d.regionVertices()) {
            double dx = v.sx(f[2 * vi]) - px, dy = v.sy(f[2 * vi + 1]) - py;
            if (dx * dx + dy * dy < bestD && TeachPipeline.isInterior(d, vi)) { bestD = dx * dx + dy * dy; best = vi; }
        }
        return best;
    }
}
