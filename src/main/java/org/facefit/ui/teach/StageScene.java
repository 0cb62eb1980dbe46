package org.facefit.ui.teach;

import java.awt.BasicStroke;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.util.Arrays;

import org.facefit.image.io.ImageFiles;
import org.facefit.teach.TeachData;

/**
 * What every stage view draws from: the teaching data, the flattened domain as drawn (rotated about
 * the disc centre so that the mouth lies below it, mirrored so that the character's left eye is on the
 * right: the face upright), the texture as an image, and the screen maps and layers the views share
 * (front view of the mesh, flattened view, texture view, the textured mesh through
 * {@link SoftwareRaster}).
 */
final class StageScene {
    private final TeachData d;
    /** Display transform of the flattened domain (rotation about the disc centre, optional mirror). */
    private final double cos, sin, mirror;
    /** #V by 2 flattened positions as drawn. */
    private final double[] flatDraw;
    private BufferedImage texImage;

    StageScene(TeachData data) {
        this.d = data;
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

    TeachData data() { return d; }

    /** #V by 2 flattened positions as drawn (read only). */
    double[] flatDraw() { return flatDraw; }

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

    /** Whether the whole contour lies in the flattened region. */
    boolean inRegion(TeachData.Contour c) {
        for (int v : c.vertices()) if (Arrays.binarySearch(d.regionVertices(), v) < 0) return false;
        return true;
    }

    BufferedImage texImage() {
        if (texImage == null) texImage = ImageFiles.toBufferedImage(d.texture());
        return texImage;
    }

    int[] faceVertices() { return d.regionVertices(); }

    int[] allVertices() {
        int[] all = new int[d.vertexCount()];
        for (int i = 0; i < all.length; i++) all[i] = i;
        return all;
    }

    /** The front view (x, y) of the given vertices fitted into r. */
    View2D frontView(Rectangle r, double[] pos, int[] vertices) {
        double[] xy = new double[2 * vertices.length];
        for (int k = 0; k < vertices.length; k++) { xy[2 * k] = pos[3 * vertices[k]]; xy[2 * k + 1] = pos[3 * vertices[k] + 1]; }
        return View2D.fit(xy, 2, r, true, 14);
    }

    /** The flattened unit square fitted into r. */
    View2D flatView(Rectangle r) {
        return new View2D(0, 0, 1, 1, r, true, 18);
    }

    /** The texture around the feature points (their box grown by a quarter on each side, clipped to the image). */
    View2D textureView(Rectangle r) {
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

    /** Draws the texture in its {@link #textureView} of r; returns that view. */
    View2D drawTexture(Graphics2D g, Rectangle r) {
        BufferedImage t = texImage();
        View2D v = textureView(r);
        g.drawImage(t, (int) v.sx(0), (int) v.sy(0), (int) (t.getWidth() * v.scale), (int) (t.getHeight() * v.scale), null);
        return v;
    }

    /** Textured front view of the whole mesh in r. */
    void texturedWhole(BufferedImage img, Rectangle r, double[] pos, double[] uv) {
        View2D v = frontView(r, pos, allVertices());
        textured(img, r, v, pos, uv, 1.0);
    }

    /** Textured front view clipped to r, blended towards the background by {@code opacity}. */
    void textured(BufferedImage img, Rectangle r, View2D v, double[] pos, double[] uv, double opacity) {
        Rectangle c = r.intersection(new Rectangle(0, 0, img.getWidth(), img.getHeight()));
        if (c.isEmpty()) return;
        int[] layer = new int[c.width * c.height];
        SoftwareRaster.drawTextured(layer, c.width, c.height, c.x, c.y, v, pos, d.triangles(), uv, d.texture());
        int[] row = new int[c.width];
        int bg = StageDraw.BG.getRGB();
        for (int y = 0; y < c.height; y++) {
            img.getRGB(c.x, c.y + y, c.width, 1, row, 0, c.width);
            for (int x = 0; x < c.width; x++) {
                int p = layer[y * c.width + x];
                if ((p >>> 24) == 0) continue;
                row[x] = opacity >= 1 ? p : StageDraw.blend(p, bg, opacity);
            }
            img.setRGB(c.x, c.y + y, c.width, 1, row, 0, c.width);
        }
    }

    /** The region's triangles in the flattened domain, one path. */
    void drawFlatMesh(Graphics2D g, View2D v) {
        double[] f = flatDraw;
        int[] tri = d.triangles();
        g.setColor(StageDraw.MESH);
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
        StageDraw.drawFast(g, p);
    }

    /** A mesh vertex chain in the front view. */
    Path2D loop3(View2D v, int[] loop, boolean closed) {
        double[] pos = d.positions();
        Path2D p = new Path2D.Double();
        for (int k = 0; k < loop.length; k++) {
            double x = v.sx(pos[3 * loop[k]]), y = v.sy(pos[3 * loop[k] + 1]);
            if (k == 0) p.moveTo(x, y); else p.lineTo(x, y);
        }
        if (closed) p.closePath();
        return p;
    }
}
