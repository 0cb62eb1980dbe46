package org.facefit.tools;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.InputStream;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.TexturePoint;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;

/**
 * The check images of {@link DefaultDataBuilder} (docs/landmarks.md): the head front and side with the landmarks and
 * contours, zoomed views of an eye, the mouth and the face border with the chosen points (in /tmp, for checking by
 * eye), and the default project's contours drawn on the photo.
 */
final class DefaultDataImages {
    private DefaultDataImages() {
    }

    /** The head views: landmarks {@code lm}, {@code contours}, the chosen points by group, the face border's path. */
    static void headViews(Mesh head, Map<String, int[]> contours, Map<String, Integer> lm,
            Map<FeatureContour.Name, List<DefaultDataBuilder.Pick>> groups, List<DefaultDataBuilder.Pick> border, int[] borderPath)
            throws Exception {
        HeadViews front = new HeadViews(head, HeadViews.View.FRONT, 900, 900, 0, 7.25, 1.25);
        HeadViews side = new HeadViews(head, HeadViews.View.SIDE_LEFT, 900, 900, -0.65, 7.25, 1.25);
        for (HeadViews hv : new HeadViews[] {front, side}) {
            Color[] colors = {new Color(230, 120, 0), new Color(0, 120, 255), new Color(0, 160, 80), new Color(160, 0, 200)};
            int i = 0;
            for (int[] c : contours.values()) hv.drawLoop(c, true, colors[i++]);
            hv.mark(lm, Color.RED, true);
        }
        front.caption("FaceFit landmarks.json: front (orthographic); red = landmark, lines = contours");
        side.caption("FaceFit landmarks.json: from the character's left (orthographic); ring = hidden");
        front.write(DefaultDataBuilder.IMAGES.resolve("landmarks-front.png"));
        side.write(DefaultDataBuilder.IMAGES.resolve("landmarks-side.png"));
        // zoomed views for checking
        HeadViews eye = new HeadViews(head, HeadViews.View.FRONT, 700, 700, -0.32, 7.28, 0.2);
        HeadViews mouthView = new HeadViews(head, HeadViews.View.FRONT, 700, 700, 0, 6.62, 0.3);
        for (HeadViews hv : new HeadViews[] {eye, mouthView}) {
            for (int[] c : contours.values()) hv.drawLoop(c, true, new Color(0, 170, 170));
            Map<String, Integer> picks = new LinkedHashMap<>();
            for (List<DefaultDataBuilder.Pick> g : groups.values()) for (DefaultDataBuilder.Pick k : g) picks.put(k.name().replace("face_border_", ""), k.vertex());
            hv.mark(picks, Color.MAGENTA, true);
        }
        eye.write(Path.of("/tmp/check-eye-r.png"));
        mouthView.write(Path.of("/tmp/check-mouth.png"));
        HeadViews borderView = new HeadViews(head, HeadViews.View.FRONT, 900, 900, 0, 7.25, 1.25);
        borderView.drawLoop(borderPath, true, new Color(160, 0, 200));
        Map<String, Integer> bp = new LinkedHashMap<>();
        for (DefaultDataBuilder.Pick k : border) bp.put(k.name().replace("face_border_", ""), k.vertex());
        borderView.mark(bp, Color.MAGENTA, true);
        borderView.write(Path.of("/tmp/check-border.png"));

    }

    /** The default project's contours and points on the embedded photo's face, 1.5× (written to {@code out}). */
    static void photoOverlay(Project p, Path out) throws Exception {
        BufferedImage img;
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            img = ImageIO.read(in);
        }
        int scale = 3;
        BufferedImage big = new BufferedImage(img.getWidth() * scale / 2, img.getHeight() * scale / 2, BufferedImage.TYPE_INT_RGB);
        Graphics2D g2 = big.createGraphics();
        g2.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g2.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        // crop to the face: pixels 120..376 × 20..276 shown 3×
        g2.drawImage(img, 0, 0, big.getWidth(), big.getHeight(), 120, 20, 376, 276, null);
        g2.setStroke(new BasicStroke(1.5f));
        Color[] colors = {new Color(230, 120, 0), new Color(0, 120, 255), new Color(0, 200, 80), new Color(200, 0, 220)};
        int ci = 0;
        double f = big.getWidth() / 256.0;
        for (FeatureContour c : p.contours()) {
            g2.setColor(colors[ci++ % 4]);
            List<TexturePoint> pts = c.resolve(p.correspondences()).stream().map(x -> x.texture()).toList();
            for (int i = 0; i < pts.size(); i++) {
                TexturePoint s = pts.get(i), e = pts.get((i + 1) % pts.size());
                g2.drawLine((int) ((s.x() - 120) * f), (int) ((s.y() - 20) * f), (int) ((e.x() - 120) * f), (int) ((e.y() - 20) * f));
                g2.fillOval((int) ((s.x() - 120) * f) - 3, (int) ((s.y() - 20) * f) - 3, 6, 6);
            }
            g2.setColor(Color.WHITE);
            TexturePoint s0 = pts.get(0);
            g2.drawString("0", (int) ((s0.x() - 120) * f) + 4, (int) ((s0.y() - 20) * f) - 4);
        }
        g2.dispose();
        ImageIO.write(big, "png", out.toFile());
    }
}
