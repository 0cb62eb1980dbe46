package org.facefit.landmarks;

import boofcv.struct.image.InterleavedU8;
import java.util.List;
import org.facefit.image.Draw;

/**
 * The check picture of {@code ./facefit landmarks --overlay}: the photo with the 478 landmarks (grey
 * dots, irises cyan), the suggested points (green when confident, shading to red as the confidence
 * falls), the chosen face's box (yellow) and the other faces' boxes (orange).
 */
public final class LandmarkOverlay {
    private LandmarkOverlay() {
    }

    public static InterleavedU8 draw(InterleavedU8 photo, LandmarkResult r, List<SuggestedPoint> points) {
        InterleavedU8 img = photo.clone();
        int dot = Math.max(1, (int) Math.round(Math.max(img.width, img.height) / 600.0));
        for (Detection d : r.others()) box(img, d, 0xFF8800, dot);
        r.face().ifPresent(f -> {
            box(img, f.detection(), 0xFFFF00, dot);
            for (int i = 0; i < FaceLandmarks.POINTS; i++) {
                int rgb = i >= FaceLandmarks.MESH_POINTS ? 0x00FFFF : 0xC0C0C0;
                Draw.fillRect(img, (int) f.x(i) - dot / 2, (int) f.y(i) - dot / 2, dot, dot, rgb);
            }
        });
        for (SuggestedPoint p : points) {
            int red = (int) Math.round(255 * (1 - p.confidence())), green = (int) Math.round(255 * p.confidence());
            int s = 3 * dot;
            Draw.fillRect(img, (int) p.x() - s / 2, (int) p.y() - s / 2, s, s, (red << 16) | (green << 8));
        }
        return img;
    }

    private static void box(InterleavedU8 img, Detection d, int rgb, int t) {
        int x0 = (int) d.x0(), y0 = (int) d.y0(), x1 = (int) (d.x0() + d.width()), y1 = (int) (d.y0() + d.height());
        Draw.line(img, x0, y0, x1, y0, t, rgb);
        Draw.line(img, x1, y0, x1, y1, t, rgb);
        Draw.line(img, x1, y1, x0, y1, t, rgb);
        Draw.line(img, x0, y1, x0, y0, t, rgb);
    }
}
