package org.facefit.ui.teach;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Locale;

import org.facefit.image.io.ImageFiles;

/**
 * Draws one stage of the stepper with Java2D into a {@link BufferedImage} (the canvas and the PNG
 * export use the same picture). Left/right panels for mesh vs texture, flattened vs texture, before
 * vs after.
 */
public final class StagePainter {
    static final Color BG = new Color(0xF4F4F6), MESH = new Color(0xB8BCC8), BORDER = new Color(0x1F4E9C),
            FEATURE = new Color(0xE0301E), CONTOUR = new Color(0x1E9C5A), CHOSEN = new Color(0xFF8C00),
            TEXT = new Color(0x202020), TEMPLATE = new Color(0x00B7FF);

    private final TeachData d;
    private BufferedImage texImage;

    /** Display transform of the flattened domain (rotation about the disc centre, optional mirror): face upright. */
    private final double cos, sin, mirror;
    /** #V by 2 flattened positions as drawn. */
    private final double[] flatDraw;

    public StagePainter(TeachData data) {
        this.d = data;
        // rotate so the mouth lies below the centre, mirror so the character's left eye is on the right
        double[] f = data.flatUV();
        double ang = 0;
        double[] mouth = centroid(f, "MOUTH"), left = centroid(f, "LEFT_EYE"), right = centroid(f, "RIGHT_EYE");
        if (mouth != null) ang = -Math.PI / 2 - Math.atan2(mouth[1] - 0.5, mouth[0] - 0.5);
        double c = Math.cos(ang), sn = Math.sin(ang), m = 1;
        if (left != null && right != null) {
            double lx = c * (left[0] - 0.5) - sn * (left[1] - 0.5), rx = c * (right[0] - 0.5) - sn * (right[1] - 0.5);
            if (lx < rx) m = -1;
        }
        cos = c; sin = sn; mirror = m;
        flatDraw = new double[f.length];
        for (int v = 0; v < f.length / 2; v++) {
            double[] q = disp(f[2 * v], f[2 * v + 1]);
            flatDraw[2 * v] = q[0];
            flatDraw[2 * v + 1] = q[1];
        }
    }

    /** A flattened point as drawn. */
    double[] disp(double x, double y) {
        double dx = x - 0.5, dy = y - 0.5;
        return new double[] {0.5 + mirror * (cos * dx - sin * dy), 0.5 + sin * dx + cos * dy};
    }

    private double[] centroid(double[] f, String prefix) {
        for (TeachData.Contour c : d.contours()) {
            if (!c.name().startsWith(prefix) || !inRegion(c)) continue;
            double x = 0, y = 0;
            for (int v : c.vertices()) { x += f[2 * v]; y += f[2 * v + 1]; }
            return new double[] {x / c.size(), y / c.size()};
        }
        return null;
    }

    /** The picture of a stage, {@code width} by {@code height} pixels. */
    public BufferedImage render(Stage stage, int width, int height) {
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
            g.setColor(BG);
            g.fillRect(0, 0, width, height);
            int cap = 22;
            Rectangle left = new Rectangle(0, cap, width / 2, height - cap), right = new Rectangle(width / 2, cap, width - width / 2, height - cap);
            Rectangle all = new Rectangle(0, cap, width, height - cap);
            switch (stage) {
                case FEATURES -> { features(g, img, left, false); texture(clip(g, right), right, false, false); caption(g, width, "mesh feature points (front view)", "texture feature points"); }
                case CONTOURS -> { features(g, img, left, true); texture(clip(g, right), right, true, false); caption(g, width, "mesh contour paths", "texture contour points by arc length"); }
                case FLATTENED -> { flat(g, all, false); caption(g, width, "flattened region: border on a circle, interior by mean value weights", null); }
                case WEIGHTS -> { flat(g, left, true); ring(g, right); caption(g, width, "flattened region (click a vertex)", "one-ring of vertex " + d.weights().vertex() + ": λ_ij"); }
                case TRANSFER -> { transferFlat(g, left); texture(clip(g, right), right, false, true); caption(g, width, "μ_p of vertex " + d.transfer().vertex() + " w.r.t. the flattened polygon", "same μ_p on the texture polygon"); }
                case UVS -> { uvMesh(clip(g, all), all); caption(g, width, "UV mesh of the face over the texture", null); }
                case TEXTURED -> { texturedWhole(img, all, d.positions(), d.uv()); caption(g, width, "textured model with the new UVs (front)", null); }
                case TEMPLATE -> { templateStage(g, img, all); caption(g, width, templateCaption(), null); }
                case REMAP -> { remapStage(g, img, left, right); caption(g, width, remapCaption(true), remapCaption(false)); }
            }
        } finally {
            g.dispose();
        }
        return img;
    }

    // ---- stages ----

    private void features(Graphics2D g, BufferedImage img, Rectangle r, boolean paths) {
        View2D v = frontView(r, d.positions(), faceVertices());
        textured(img, r, v, d.positions(), d.uv(), 0.55);
        if (paths) {
            for (TeachData.Contour c : d.contours()) {
                g.setColor(CONTOUR);
                g.setStroke(new BasicStroke(2f));
                g.draw(loop3(v, c.vertices(), true));
            }
        }
        int k = 0;
        for (TeachData.Feature f : d.features()) dot(g, v.sx(f.x()), v.sy(f.y()), paths ? 5 : 7, FEATURE, paths ? null : Integer.toString(k++));
    }

    /** Texture with feature points, contour points or the transfer polygon. */
    private void texture(Graphics2D g, Rectangle r, boolean contourPoints, boolean transfer) {
        BufferedImage t = texImage();
        View2D v = textureView(r);
        g.drawImage(t, (int) v.sx(0), (int) v.sy(0), (int) (t.getWidth() * v.scale), (int) (t.getHeight() * v.scale), null);
        if (contourPoints) {
            for (TeachData.Contour c : d.contours()) {
                double[] p = c.texturePx();
                g.setColor(CONTOUR);
                g.setStroke(new BasicStroke(1.2f));
                Path2D path = new Path2D.Double();
                for (int k = 0; k < c.size(); k++) {
                    if (k == 0) path.moveTo(v.sx(p[0]), v.sy(p[1])); else path.lineTo(v.sx(p[2 * k]), v.sy(p[2 * k + 1]));
                }
                path.closePath();
                g.draw(path);
                for (int k = 0; k < c.size(); k++) dot(g, v.sx(p[2 * k]), v.sy(p[2 * k + 1]), 3, CONTOUR, null);
            }
        }
        if (!transfer) {
            int k = 0;
            for (TeachData.Feature f : d.features()) dot(g, v.sx(f.texX()), v.sy(f.texY()), contourPoints ? 5 : 7, FEATURE, contourPoints ? null : Integer.toString(k++));
            return;
        }
        TeachData.Transfer tr = d.transfer();
        double[] tp = tr.texPolygon();
        int w = d.texture().width, h = d.texture().height;
        spokes(g, tr, tp, x -> v.sx(x * w), y -> v.sy((1 - y) * h), tr.uv()[0], tr.uv()[1]);
        polygons(g, tr, tp, x -> v.sx(x * w), y -> v.sy((1 - y) * h));
        dot(g, v.sx(tr.uv()[0] * w), v.sy((1 - tr.uv()[1]) * h), 8, CHOSEN, null);
    }

    private void flat(Graphics2D g, Rectangle r, boolean highlight) {
        View2D v = flatView(r);
        drawFlatMesh(g, v);
        TeachData.Contour b = d.border();
        g.setColor(BORDER);
        g.setStroke(new BasicStroke(2.5f));
        g.draw(loop2(v, flatDraw, b.vertices()));
        g.setColor(CONTOUR);
        g.setStroke(new BasicStroke(1.8f));
        for (TeachData.Contour c : d.contours()) if (c != b && inRegion(c)) g.draw(loop2(v, flatDraw, c.vertices()));
        if (highlight) {
            int vi = d.weights().vertex();
            dot(g, v.sx(flatDraw[2 * vi]), v.sy(flatDraw[2 * vi + 1]), 9, CHOSEN, null);
        }
    }

    /** The one-ring of the chosen vertex, zoomed, in the flattened domain. */
    private void ring(Graphics2D g, Rectangle r) {
        TeachData.VertexWeights w = d.weights();
        double[] f = flatDraw;
        int n = w.ring().length;
        double[] pts = new double[2 * (n + 1)];
        for (int j = 0; j < n; j++) { pts[2 * j] = f[2 * w.ring()[j]]; pts[2 * j + 1] = f[2 * w.ring()[j] + 1]; }
        pts[2 * n] = f[2 * w.vertex()];
        pts[2 * n + 1] = f[2 * w.vertex() + 1];
        Rectangle inner = new Rectangle(r.x, r.y, r.width, r.height - 70);
        View2D v = View2D.fit(pts, 2, inner, true, 60);
        double cx = v.sx(pts[2 * n]), cy = v.sy(pts[2 * n + 1]);
        g.setFont(g.getFont().deriveFont(Font.PLAIN, 12f));
        for (int j = 0; j < n; j++) {
            double x = v.sx(pts[2 * j]), y = v.sy(pts[2 * j + 1]);
            double x2 = v.sx(pts[2 * ((j + 1) % n)]), y2 = v.sy(pts[2 * ((j + 1) % n) + 1]);
            g.setColor(MESH.darker());
            g.setStroke(new BasicStroke(1.2f));
            g.draw(new Line2D.Double(x, y, x2, y2));
            g.setColor(CHOSEN);
            g.setStroke(new BasicStroke((float) (1 + 12 * w.lambda()[j])));
            g.draw(new Line2D.Double(cx, cy, x, y));
            // angle α_j label between spokes j and j+1 (3D angle, degrees)
            double mx = (x + x2) / 2 * 0.45 + cx * 0.55, my = (y + y2) / 2 * 0.45 + cy * 0.55;
            g.setColor(new Color(0x6A3FB0));
            g.drawString(String.format(Locale.ROOT, "α%d=%.0f°", j, Math.toDegrees(w.angles()[j])), (float) mx - 22, (float) my + 4);
        }
        for (int j = 0; j < n; j++) {
            double x = v.sx(pts[2 * j]), y = v.sy(pts[2 * j + 1]);
            dot(g, x, y, 7, BORDER, null);
            double dx = x - cx, dy = y - cy, len = Math.max(1, Math.hypot(dx, dy));
            g.setColor(TEXT);
            g.drawString(String.format(Locale.ROOT, "λ=%.3f", w.lambda()[j]), (float) (x + 14 * dx / len) - 20, (float) (y + 14 * dy / len) + 4);
        }
        dot(g, cx, cy, 10, CHOSEN, null);
        double[] u = d.flatUV();
        double sum = 0, rx = 0, ry = 0;
        for (int j = 0; j < n; j++) { sum += w.lambda()[j]; rx += w.lambda()[j] * u[2 * w.ring()[j]]; ry += w.lambda()[j] * u[2 * w.ring()[j] + 1]; }
        g.setColor(TEXT);
        g.setFont(g.getFont().deriveFont(Font.PLAIN, 13f));
        int ty = r.y + r.height - 48;
        g.drawString(String.format(Locale.ROOT, "Σλ = %.12f", sum), r.x + 16, ty);
        g.drawString(String.format(Locale.ROOT, "Σλ·u_j = (%.9f, %.9f)", rx, ry), r.x + 16, ty + 18);
        g.drawString(String.format(Locale.ROOT, "u_i      = (%.9f, %.9f)", u[2 * w.vertex()], u[2 * w.vertex() + 1]), r.x + 16, ty + 36);
    }

    private void transferFlat(Graphics2D g, Rectangle r) {
        View2D v = flatView(r);
        drawFlatMesh(g, v);
        TeachData.Transfer tr = d.transfer();
        double[] fp = tr.flatPolygon().clone();
        for (int p = 0; p < fp.length / 2; p++) { double[] q = disp(fp[2 * p], fp[2 * p + 1]); fp[2 * p] = q[0]; fp[2 * p + 1] = q[1]; }
        double[] pt = disp(tr.flatPoint()[0], tr.flatPoint()[1]);
        spokes(g, tr, fp, v::sx, v::sy, pt[0], pt[1]);
        polygons(g, tr, fp, v::sx, v::sy);
        dot(g, v.sx(pt[0]), v.sy(pt[1]), 8, CHOSEN, null);
    }

    private void uvMesh(Graphics2D g, Rectangle r) {
        BufferedImage t = texImage();
        View2D v = textureView(r);
        g.drawImage(t, (int) v.sx(0), (int) v.sy(0), (int) (t.getWidth() * v.scale), (int) (t.getHeight() * v.scale), null);
        int w = d.texture().width, h = d.texture().height;
        double[] uv = d.uv();
        int[] tri = d.triangles();
        g.setColor(new Color(255, 255, 255, 150));
        g.setStroke(new BasicStroke(1f));
        Path2D p = new Path2D.Float(Path2D.WIND_NON_ZERO, 4 * d.regionTriangles().length);
        for (int f : d.regionTriangles()) {
            for (int c = 0; c < 3; c++) {
                int vi = tri[3 * f + c];
                double x = v.sx(uv[2 * vi] * w), y = v.sy((1 - uv[2 * vi + 1]) * h);
                if (c == 0) p.moveTo(x, y); else p.lineTo(x, y);
            }
            p.closePath();
        }
        drawFast(g, p);
        for (TeachData.Feature f : d.features()) dot(g, v.sx(f.texX()), v.sy(f.texY()), 5, FEATURE, null);
    }

    private void templateStage(Graphics2D g, BufferedImage img, Rectangle r) {
        View2D v = frontView(r, d.positions(), faceVertices());
        textured(img, r, v, d.positions(), d.uv(), 1.0);
        g.setStroke(new BasicStroke(2.5f));
        for (TeachData.TemplateFit t : d.templates()) drawCurves(g, v, t.curves(), TEMPLATE);
        for (TeachData.Contour c : d.contours()) {
            if (c == d.border()) continue;
            for (int vi : c.vertices()) dot(g, v.sx(d.positions()[3 * vi]), v.sy(d.positions()[3 * vi + 1]), 4, CONTOUR, null);
        }
        if (d.templates().isEmpty()) { message(g, r, "no mouth or eye contour: no template to fit"); return; }
        // the fitted parameters (non-zero ones; a closed mouth has no upper/lower curves)
        g.setFont(g.getFont().deriveFont(Font.PLAIN, 12f));
        int y = r.y + 18;
        for (TeachData.TemplateFit t : d.templates()) {
            StringBuilder sb = new StringBuilder(t.name()).append(':');
            for (int i = 0; i < t.parameters().size(); i++) {
                if (t.values()[i] != 0) sb.append(String.format(Locale.ROOT, "  %s=%.4f", t.parameters().get(i), t.values()[i]));
            }
            g.setColor(new Color(255, 255, 255, 200));
            g.fillRect(r.x + 6, y - 13, g.getFontMetrics().stringWidth(sb.toString()) + 8, 17);
            g.setColor(TEXT);
            g.drawString(sb.toString(), r.x + 10, y);
            y += 19;
        }
    }

    private void remapStage(Graphics2D g, BufferedImage img, Rectangle left, Rectangle right) {
        TeachData.Remap m = d.remap();
        if (m == null) { message(g, left, "no template: nothing to drag"); return; }
        int[] zoom = zoomVertices(m.template());
        View2D vl = frontView(left, d.positions(), zoom);
        View2D vr = frontView(right, d.positions(), zoom);
        textured(img, left, vl, d.positions(), d.uv(), 1.0);
        textured(img, right, vr, m.positionsAfter(), m.uvAfter(), 1.0);
        g.setStroke(new BasicStroke(2f));
        for (TeachData.TemplateFit t : d.templates()) if (t.name().equals(m.template())) drawCurves(g, vl, t.curves(), TEMPLATE);
        drawCurves(g, vr, m.curvesAfter(), TEMPLATE);
        g.setColor(Color.DARK_GRAY);
        g.drawLine(left.x + left.width, left.y, left.x + left.width, left.y + left.height);
    }

    private String templateCaption() {
        StringBuilder sb = new StringBuilder("template fit:");
        for (TeachData.TemplateFit t : d.templates()) sb.append(String.format(Locale.ROOT, " %s rms %.4f", t.name(), t.rms()));
        return sb.toString();
    }

    private String remapCaption(boolean before) {
        TeachData.Remap m = d.remap();
        if (m == null) return before ? "before" : "after";
        if (m.demo()) {
            return before ? String.format(Locale.ROOT, "demo (nothing dragged) before: %s %s = %.4f", m.template(), m.parameter(), m.before())
                    : String.format(Locale.ROOT, "demo after: %s = %.4f, remapped", m.parameter(), m.after());
        }
        int n = m.changes().size();
        if (m.parameter().equals("open")) return before ? "fitted: " + m.template() + " open" : "your drag: " + m.template() + " closed, remapped";
        return before ? String.format(Locale.ROOT, "fitted: %s %s = %.4f", m.template(), m.parameter(), m.before())
                : String.format(Locale.ROOT, "your drag: %s = %.4f%s, remapped", m.parameter(), m.after(),
                        n > 1 ? " (+" + (n - 1) + " more)" : "");
    }

    // ---- helpers ----

    /** Thousands of thin edges: drawn without antialiasing (several times faster; the lines are 1 px anyway). */
    private static void drawFast(Graphics2D g, java.awt.Shape s) {
        Object aa = g.getRenderingHint(RenderingHints.KEY_ANTIALIASING);
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_OFF);
        g.draw(s);
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, aa);
    }

    /** A copy of g clipped to r (left to the garbage collector; Java2D copies hold no native resources here). */
    private static Graphics2D clip(Graphics2D g, Rectangle r) {
        Graphics2D c = (Graphics2D) g.create();
        c.clip(r);
        return c;
    }

    private void drawCurves(Graphics2D g, View2D v, List<double[]> curves, Color c) {
        if (curves == null) return;
        g.setColor(c);
        for (double[] p : curves) {
            Path2D path = new Path2D.Double();
            for (int k = 0; k < p.length / 3; k++) {
                if (k == 0) path.moveTo(v.sx(p[0]), v.sy(p[1])); else path.lineTo(v.sx(p[3 * k]), v.sy(p[3 * k + 1]));
            }
            g.draw(path);
        }
    }

    /** Vertices of the contour a template was fitted to, widened: the zoom of the remap stage. */
    private int[] zoomVertices(String template) {
        String contour = template.equals("left-eye") ? "LEFT_EYE" : template.equals("right-eye") ? "RIGHT_EYE" : "MOUTH";
        for (TeachData.Contour c : d.contours()) if (c.name().startsWith(contour)) {
            // pad the box by half its size on every side
            double[] p = d.positions();
            double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
            for (int vi : c.vertices()) { minX = Math.min(minX, p[3 * vi]); maxX = Math.max(maxX, p[3 * vi]); minY = Math.min(minY, p[3 * vi + 1]); maxY = Math.max(maxY, p[3 * vi + 1]); }
            double pad = 0.5 * Math.max(maxX - minX, maxY - minY);
            java.util.List<Integer> in = new java.util.ArrayList<>();
            for (int vi = 0; vi < p.length / 3; vi++) {
                if (p[3 * vi] >= minX - pad && p[3 * vi] <= maxX + pad && p[3 * vi + 1] >= minY - pad && p[3 * vi + 1] <= maxY + pad) in.add(vi);
            }
            return in.stream().mapToInt(Integer::intValue).toArray();
        }
        return faceVertices();
    }

    private int[] faceVertices() { return d.regionVertices(); }

    private View2D frontView(Rectangle r, double[] pos, int[] vertices) {
        double[] xy = new double[2 * vertices.length];
        for (int k = 0; k < vertices.length; k++) { xy[2 * k] = pos[3 * vertices[k]]; xy[2 * k + 1] = pos[3 * vertices[k] + 1]; }
        return View2D.fit(xy, 2, r, true, 14);
    }

    private View2D flatView(Rectangle r) {
        return new View2D(0, 0, 1, 1, r, true, 18);
    }

    /** The texture around the feature points (their box grown by a quarter on each side, clipped to the image). */
    private View2D textureView(Rectangle r) {
        double minX = Double.MAX_VALUE, minY = Double.MAX_VALUE, maxX = -Double.MAX_VALUE, maxY = -Double.MAX_VALUE;
        for (TeachData.Feature f : d.features()) {
            minX = Math.min(minX, f.texX()); maxX = Math.max(maxX, f.texX());
            minY = Math.min(minY, f.texY()); maxY = Math.max(maxY, f.texY());
        }
        if (d.features().isEmpty()) return new View2D(0, 0, d.texture().width, d.texture().height, r, false, 10);
        double pad = 0.25 * Math.max(maxX - minX, maxY - minY);
        return new View2D(Math.max(0, minX - pad), Math.max(0, minY - pad), Math.min(d.texture().width, maxX + pad),
                Math.min(d.texture().height, maxY + pad), r, false, 10);
    }

    private void texturedWhole(BufferedImage img, Rectangle r, double[] pos, double[] uv) {
        View2D v = frontView(r, pos, allVertices());
        textured(img, r, v, pos, uv, 1.0);
    }

    /** Textured front view clipped to r, blended towards the background by {@code opacity}. */
    private void textured(BufferedImage img, Rectangle r, View2D v, double[] pos, double[] uv, double opacity) {
        Rectangle c = r.intersection(new Rectangle(0, 0, img.getWidth(), img.getHeight()));
        if (c.isEmpty()) return;
        int[] layer = new int[c.width * c.height];
        SoftwareRaster.drawTextured(layer, c.width, c.height, c.x, c.y, v, pos, d.triangles(), uv, d.texture());
        int[] row = new int[c.width];
        int bg = BG.getRGB();
        for (int y = 0; y < c.height; y++) {
            img.getRGB(c.x, c.y + y, c.width, 1, row, 0, c.width);
            for (int x = 0; x < c.width; x++) {
                int p = layer[y * c.width + x];
                if ((p >>> 24) == 0) continue;
                row[x] = opacity >= 1 ? p : blend(p, bg, opacity);
            }
            img.setRGB(c.x, c.y + y, c.width, 1, row, 0, c.width);
        }
    }

    private int[] allVertices() {
        int[] all = new int[d.vertexCount()];
        for (int i = 0; i < all.length; i++) all[i] = i;
        return all;
    }

    private static int blend(int c, int bg, double a) {
        int r = (int) (((c >> 16) & 255) * a + ((bg >> 16) & 255) * (1 - a));
        int g = (int) (((c >> 8) & 255) * a + ((bg >> 8) & 255) * (1 - a));
        int b = (int) ((c & 255) * a + (bg & 255) * (1 - a));
        return 0xFF000000 | r << 16 | g << 8 | b;
    }

    private void drawFlatMesh(Graphics2D g, View2D v) {
        double[] f = flatDraw;
        int[] tri = d.triangles();
        g.setColor(MESH);
        g.setStroke(new BasicStroke(1f));
        // one path for all triangles: far fewer Java2D calls than one per triangle
        Path2D p = new Path2D.Float(Path2D.WIND_NON_ZERO, 4 * d.regionTriangles().length);
        for (int t : d.regionTriangles()) {
            for (int c = 0; c < 3; c++) {
                int vi = tri[3 * t + c];
                if (c == 0) p.moveTo(v.sx(f[2 * vi]), v.sy(f[2 * vi + 1])); else p.lineTo(v.sx(f[2 * vi]), v.sy(f[2 * vi + 1]));
            }
            p.closePath();
        }
        drawFast(g, p);
    }

    private boolean inRegion(TeachData.Contour c) {
        for (int v : c.vertices()) if (java.util.Arrays.binarySearch(d.regionVertices(), v) < 0) return false;
        return true;
    }

    private interface Coord { double at(double x); }

    /** Loops of the transfer polygon (border blue, holes green). */
    private void polygons(Graphics2D g, TeachData.Transfer tr, double[] p, Coord sx, Coord sy) {
        int[] s = tr.loopStarts();
        for (int l = 0; l + 1 < s.length; l++) {
            Path2D path = new Path2D.Double();
            for (int k = s[l]; k < s[l + 1]; k++) {
                if (k == s[l]) path.moveTo(sx.at(p[2 * k]), sy.at(p[2 * k + 1])); else path.lineTo(sx.at(p[2 * k]), sy.at(p[2 * k + 1]));
            }
            path.closePath();
            g.setColor(l == 0 ? BORDER : CONTOUR);
            g.setStroke(new BasicStroke(2f));
            g.draw(path);
        }
    }

    /** Lines from the point to the polygon vertices, opacity by |μ_p| relative to the largest. */
    private void spokes(Graphics2D g, TeachData.Transfer tr, double[] p, Coord sx, Coord sy, double x, double y) {
        double max = 0;
        for (double m : tr.mu()) max = Math.max(max, Math.abs(m));
        g.setStroke(new BasicStroke(1f));
        for (int k = 0; k < tr.polygonSize(); k++) {
            int a = (int) Math.round(200 * Math.abs(tr.mu()[k]) / max) + 20;
            g.setColor(tr.mu()[k] >= 0 ? new Color(255, 140, 0, Math.min(255, a)) : new Color(120, 0, 200, Math.min(255, a)));
            g.draw(new Line2D.Double(sx.at(x), sy.at(y), sx.at(p[2 * k]), sy.at(p[2 * k + 1])));
        }
    }

    private static Path2D loop2(View2D v, double[] f, int[] loop) {
        Path2D p = new Path2D.Double();
        for (int k = 0; k < loop.length; k++) {
            double x = v.sx(f[2 * loop[k]]), y = v.sy(f[2 * loop[k] + 1]);
            if (k == 0) p.moveTo(x, y); else p.lineTo(x, y);
        }
        p.closePath();
        return p;
    }

    private Path2D loop3(View2D v, int[] loop, boolean closed) {
        double[] pos = d.positions();
        Path2D p = new Path2D.Double();
        for (int k = 0; k < loop.length; k++) {
            double x = v.sx(pos[3 * loop[k]]), y = v.sy(pos[3 * loop[k] + 1]);
            if (k == 0) p.moveTo(x, y); else p.lineTo(x, y);
        }
        if (closed) p.closePath();
        return p;
    }

    private static void dot(Graphics2D g, double x, double y, double size, Color c, String label) {
        g.setColor(c);
        g.fill(new Ellipse2D.Double(x - size / 2, y - size / 2, size, size));
        g.setColor(Color.WHITE);
        g.setStroke(new BasicStroke(1f));
        g.draw(new Ellipse2D.Double(x - size / 2, y - size / 2, size, size));
        if (label != null) {
            g.setFont(g.getFont().deriveFont(Font.PLAIN, 9f));
            g.setColor(Color.BLACK);
            g.drawString(label, (float) (x + size / 2 + 1), (float) (y - 2));
        }
    }

    private static void caption(Graphics2D g, int width, String left, String right) {
        g.setColor(TEXT);
        g.setFont(g.getFont().deriveFont(Font.BOLD, 13f));
        g.drawString(left, 10, 16);
        if (right != null) g.drawString(right, width / 2 + 10, 16);
    }

    private static void message(Graphics2D g, Rectangle r, String text) {
        g.setColor(TEXT);
        g.drawString(text, r.x + 20, r.y + r.height / 2);
    }

    private BufferedImage texImage() {
        if (texImage == null) texImage = ImageFiles.toBufferedImage(d.texture());
        return texImage;
    }

    /** Screen rectangle → data for clicks in the WEIGHTS/TRANSFER/FLATTENED views: the flattened vertex nearest a pixel. */
    public int pickFlatVertex(Stage stage, int width, int height, int px, int py, double maxPixels) {
        int cap = 22;
        Rectangle r = stage == Stage.FLATTENED ? new Rectangle(0, cap, width, height - cap) : new Rectangle(0, cap, width / 2, height - cap);
        if (!r.contains(px, py)) return -1;
        View2D v = flatView(r);
        double[] f = flatDraw;
        int best = -1;
        double bestD = maxPixels * maxPixels;
        for (int vi : d.regionVertices()) {
            double dx = v.sx(f[2 * vi]) - px, dy = v.sy(f[2 * vi + 1]) - py;
            if (dx * dx + dy * dy < bestD && TeachPipeline.isInterior(d, vi)) { bestD = dx * dx + dy * dy; best = vi; }
        }
        return best;
    }
}
