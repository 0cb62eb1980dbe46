package org.facefit.tools;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import org.facefit.mesh.Mesh;

/**
 * A throwaway software z-buffer rasteriser (test side, AWT allowed here) that draws the head
 * orthographically from the front or the side, with its quad/triangle edges, and marks vertices
 * and vertex loops. Used to check landmarks by eye (docs/landmarks.md).
 */
public final class HeadViews {
    /** Which way the camera looks. FRONT: screen x = +x (character's left on the image's right). SIDE: from the character's left (+x), screen x = -z. */
    public enum View { FRONT, SIDE_LEFT, SIDE_RIGHT }

    private final Mesh mesh;
    private final View view;
    private final int w, h;
    private final double cx, cy, scale;
    private final BufferedImage image;
    private final double[] depth;

    /** Renders the part of the head in the screen-space window centred at (cx, cy) (mesh units) of half-height halfExtent. */
    public HeadViews(Mesh mesh, View view, int w, int h, double cx, double cy, double halfExtent) {
        this.mesh = mesh;
        this.view = view;
        this.w = w;
        this.h = h;
        this.cx = cx;
        this.cy = cy;
        this.scale = h / (2 * halfExtent);
        this.image = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        this.depth = new double[w * h];
        java.util.Arrays.fill(depth, Double.NEGATIVE_INFINITY);
        rasterise();
    }

    /** Screen x of a 3D point. */
    public double sx(double x, double y, double z) {
        double u = switch (view) { case FRONT -> x; case SIDE_LEFT -> -z; case SIDE_RIGHT -> z; };
        return (u - cx) * scale + w / 2.0;
    }

    public double sy(double x, double y, double z) { return (cy - y) * scale + h / 2.0; }

    /** Depth toward the camera (larger is nearer). */
    public double sd(double x, double y, double z) {
        return switch (view) { case FRONT -> z; case SIDE_LEFT -> x; case SIDE_RIGHT -> -x; };
    }

    private void rasterise() {
        int[] tri = mesh.triangles();
        int[] src = mesh.triangleSourceFaces();
        for (int i = 0; i < w * h; i++) image.setRGB(i % w, i / w, 0xffffff);
        for (int t = 0; t < mesh.triangleCount(); t++) {
            int a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
            double[] X = new double[3], Y = new double[3], D = new double[3];
            int[] vs = {a, b, c};
            for (int k = 0; k < 3; k++) {
                int v = vs[k];
                X[k] = sx(mesh.x(v), mesh.y(v), mesh.z(v));
                Y[k] = sy(mesh.x(v), mesh.y(v), mesh.z(v));
                D[k] = sd(mesh.x(v), mesh.y(v), mesh.z(v));
            }
            // face normal and Lambert shade toward the camera
            double ux = mesh.x(b) - mesh.x(a), uy = mesh.y(b) - mesh.y(a), uz = mesh.z(b) - mesh.z(a);
            double vx = mesh.x(c) - mesh.x(a), vy = mesh.y(c) - mesh.y(a), vz = mesh.z(c) - mesh.z(a);
            double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
            double nl = Math.sqrt(nx * nx + ny * ny + nz * nz);
            if (nl == 0) continue;
            double toward = switch (view) { case FRONT -> nz; case SIDE_LEFT -> nx; case SIDE_RIGHT -> -nx; } / nl;
            double shade = 0.25 + 0.75 * Math.abs(toward);
            boolean back = toward < 0;
            double area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
            if (Math.abs(area) < 1e-12) continue;
            int x0 = (int) Math.max(0, Math.floor(Math.min(X[0], Math.min(X[1], X[2]))));
            int x1 = (int) Math.min(w - 1, Math.ceil(Math.max(X[0], Math.max(X[1], X[2]))));
            int y0 = (int) Math.max(0, Math.floor(Math.min(Y[0], Math.min(Y[1], Y[2]))));
            int y1 = (int) Math.min(h - 1, Math.ceil(Math.max(Y[0], Math.max(Y[1], Y[2]))));
            double[] edgeLen = new double[3];
            for (int k = 0; k < 3; k++) edgeLen[k] = Math.hypot(X[(k + 2) % 3] - X[(k + 1) % 3], Y[(k + 2) % 3] - Y[(k + 1) % 3]);
            // the diagonal that splits a quad is not drawn: it is the edge shared with the sibling triangle
            for (int py = y0; py <= y1; py++) {
                for (int px = x0; px <= x1; px++) {
                    double qx = px + 0.5, qy = py + 0.5;
                    double l0 = ((X[1] - qx) * (Y[2] - qy) - (X[2] - qx) * (Y[1] - qy)) / area;
                    double l1 = ((X[2] - qx) * (Y[0] - qy) - (X[0] - qx) * (Y[2] - qy)) / area;
                    double l2 = 1 - l0 - l1;
                    if (l0 < 0 || l1 < 0 || l2 < 0) continue;
                    double d = l0 * D[0] + l1 * D[1] + l2 * D[2];
                    int idx = py * w + px;
                    if (d <= depth[idx]) continue;
                    depth[idx] = d;
                    double[] l = {l0, l1, l2};
                    boolean edge = false;
                    for (int k = 0; k < 3; k++) {
                        double dist = l[k] * Math.abs(area) / Math.max(edgeLen[k], 1e-9);
                        if (dist < 0.6 && !isDiagonal(t, k, src)) edge = true;
                    }
                    int base = back ? 0xb0a0a0 : 0xf0eee0;
                    int r = (int) (((base >> 16) & 255) * shade), g = (int) (((base >> 8) & 255) * shade), bl = (int) ((base & 255) * shade);
                    if (edge) { r = r * 6 / 10; g = g * 6 / 10; bl = Math.min(255, bl * 8 / 10 + 40); }
                    image.setRGB(px, py, (r << 16) | (g << 8) | bl);
                }
            }
        }
    }

    /** Whether the edge opposite corner k of triangle t is shared with a triangle of the same source quad. */
    private boolean isDiagonal(int t, int k, int[] src) {
        int a = mesh.vertex(t, (k + 1) % 3), b = mesh.vertex(t, (k + 2) % 3);
        for (int u : new int[] {t - 1, t + 1}) {
            if (u < 0 || u >= mesh.triangleCount() || src[u] != src[t]) continue;
            int hits = 0;
            for (int c = 0; c < 3; c++) if (mesh.vertex(u, c) == a || mesh.vertex(u, c) == b) hits++;
            if (hits == 2) return true;
        }
        return false;
    }

    /** Whether vertex v is visible (not hidden behind other surface) in this view. */
    public boolean visible(int v) {
        int px = (int) sx(mesh.x(v), mesh.y(v), mesh.z(v)), py = (int) sy(mesh.x(v), mesh.y(v), mesh.z(v));
        if (px < 0 || py < 0 || px >= w || py >= h) return false;
        double d = sd(mesh.x(v), mesh.y(v), mesh.z(v));
        double best = Double.NEGATIVE_INFINITY;
        for (int dy = -1; dy <= 1; dy++) for (int dx = -1; dx <= 1; dx++) {
            int x = px + dx, y = py + dy;
            if (x >= 0 && y >= 0 && x < w && y < h) best = Math.max(best, depth[y * w + x]);
        }
        return d >= best - 0.02;
    }

    /** Draws a vertex loop (closed) or chain. */
    public void drawLoop(int[] loop, boolean closed, Color color) {
        Graphics2D g = graphics();
        g.setColor(color);
        g.setStroke(new BasicStroke(2f));
        int n = closed ? loop.length : loop.length - 1;
        for (int k = 0; k < n; k++) {
            int a = loop[k], b = loop[(k + 1) % loop.length];
            if (!visible(a) && !visible(b)) continue;
            g.drawLine((int) px(a), (int) py(a), (int) px(b), (int) py(b));
        }
        g.dispose();
    }

    /** Marks named vertices: filled dot when visible, ring when hidden, with the name. */
    public void mark(Map<String, Integer> named, Color color, boolean labels) {
        Graphics2D g = graphics();
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, Math.max(11, h / 70)));
        for (Map.Entry<String, Integer> e : named.entrySet()) {
            int v = e.getValue();
            double x = px(v), y = py(v);
            g.setColor(color);
            int r = Math.max(3, h / 160);
            if (visible(v)) g.fillOval((int) x - r, (int) y - r, 2 * r, 2 * r);
            else g.drawOval((int) x - r, (int) y - r, 2 * r, 2 * r);
            if (labels) {
                g.setColor(Color.BLACK);
                g.drawString(e.getKey(), (int) x + r + 1, (int) y - r);
            }
        }
        g.dispose();
    }

    /** Marks every vertex id in the window (for choosing by number), small text. */
    public void numberVertices(List<Integer> ids) {
        Graphics2D g = graphics();
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 9));
        g.setColor(new Color(0, 110, 0));
        for (int v : ids) {
            if (!visible(v)) continue;
            g.drawString(Integer.toString(v), (int) px(v) + 1, (int) py(v) - 1);
            g.fillRect((int) px(v) - 1, (int) py(v) - 1, 2, 2);
        }
        g.dispose();
    }

    public void caption(String text) {
        Graphics2D g = graphics();
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 14));
        g.setColor(Color.DARK_GRAY);
        g.drawString(text, 8, h - 10);
        g.dispose();
    }

    public double px(int v) { return sx(mesh.x(v), mesh.y(v), mesh.z(v)); }
    public double py(int v) { return sy(mesh.x(v), mesh.y(v), mesh.z(v)); }

    private Graphics2D graphics() {
        Graphics2D g = image.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        return g;
    }

    public BufferedImage image() { return image; }

    public void write(Path file) throws IOException {
        ImageIO.write(image, "png", file.toFile());
    }
}
