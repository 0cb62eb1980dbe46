package org.facefit.facespace;

import boofcv.struct.image.InterleavedU8;
import java.util.Locale;
import org.facefit.image.Draw;
import org.facefit.image.PixelFont;
import org.facefit.image.Rgba;

/**
 * The explained-variance plot of a two-level face space (the paper's Fig. 2 hierarchy, §2): one
 * panel per space, the global one first, then one per {@link FaceRegion}. In each panel a bar per
 * kept mode shows its share λ_i / Σλ of the space's total variance, a line the cumulative share, and
 * a dashed line the keep fraction; both on one 0–100 % axis. Drawn into an RGBA image without AWT.
 */
public final class VariancePlot {
    static final int PANEL_W = 400, PANEL_H = 240, COLUMNS = 3, SCALE = 2;
    static final int BACKGROUND = 0xFFFFFF, AXIS = 0x303030, BAR = 0x4A7FC1, CUMULATIVE = 0xD0542C, KEEP = 0x8A8A8A, GRID = 0xE4E4E4;
    private static final int LEFT = 52, RIGHT = 14, TOP = 30, BOTTOM = 30;

    private VariancePlot() {
    }

    /** The plot of every space of {@code fs}, {@value #COLUMNS} panels a row. */
    public static InterleavedU8 draw(FaceSpace fs) {
        FaceRegion[] regions = FaceRegion.values();
        int panels = 1 + regions.length, rows = (panels + COLUMNS - 1) / COLUMNS;
        InterleavedU8 img = Rgba.create(COLUMNS * PANEL_W, rows * PANEL_H);
        Draw.fillRect(img, 0, 0, img.width, img.height, BACKGROUND);
        panel(img, 0, 0, "global", fs.global(), fs.keepFraction());
        for (int r = 0; r < regions.length; r++) {
            int p = r + 1;
            panel(img, p % COLUMNS * PANEL_W, p / COLUMNS * PANEL_H, regions[r].name().replace('_', ' '), fs.region(regions[r]),
                    fs.keepFraction());
        }
        return img;
    }

    /** One panel with its top-left corner at (x0, y0). */
    static void panel(InterleavedU8 img, int x0, int y0, String name, PcaSpace s, double keep) {
        int k = s.modeCount();
        int px = x0 + LEFT, py = y0 + TOP, pw = PANEL_W - LEFT - RIGHT, ph = PANEL_H - TOP - BOTTOM;
        String title = String.format(Locale.ROOT, "%s: %d modes, %.1f%%", name, k, 100 * s.explained(k));
        PixelFont.draw(img, x0 + LEFT, y0 + 8, title, SCALE, AXIS);
        for (int t = 0; t <= 4; t++) {
            int y = py + ph - t * ph / 4;
            Draw.fillRect(img, px, y, pw, 1, GRID);
            if (t % 2 == 0) {
                String label = (25 * t) + "%";
                PixelFont.draw(img, px - 6 - PixelFont.width(label, SCALE), y - PixelFont.HEIGHT * SCALE / 2, label, SCALE, AXIS);
            }
        }
        double total = s.totalVariance();
        if (k > 0 && total > 0) {
            double slot = (double) pw / k;
            int bw = Math.max(1, (int) Math.floor(slot * 0.7));
            int lastX = -1, lastY = -1;
            for (int i = 0; i < k; i++) {
                int cx = px + (int) Math.round((i + 0.5) * slot);
                int bh = (int) Math.round(ph * s.variance(i) / total);
                Draw.fillRect(img, cx - bw / 2, py + ph - bh, bw, bh, BAR);
                int cy = py + ph - (int) Math.round(ph * s.explained(i + 1));
                if (lastX >= 0) Draw.line(img, lastX, lastY, cx, cy, 2, CUMULATIVE);
                lastX = cx;
                lastY = cy;
            }
            int ky = py + ph - (int) Math.round(ph * keep);
            for (int x = px; x < px + pw; x += 8) Draw.fillRect(img, x, ky, 4, 1, KEEP);
            PixelFont.draw(img, px, py + ph + 8, "1", SCALE, AXIS);
            String last = Integer.toString(k);
            PixelFont.draw(img, px + pw - PixelFont.width(last, SCALE), py + ph + 8, last, SCALE, AXIS);
            PixelFont.draw(img, px + pw / 2 - PixelFont.width("mode", SCALE) / 2, py + ph + 8, "mode", SCALE, AXIS);
        }
        Draw.fillRect(img, px, py, 1, ph + 1, AXIS);
        Draw.fillRect(img, px, py + ph, pw, 1, AXIS);
    }
}
