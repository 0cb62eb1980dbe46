package org.facefit.ui.teach.space;

import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.util.Arrays;

import org.facefit.image.TriangleRaster;

/**
 * A small z-buffered rasterizer of a head in a {@link FaceView}: each front-facing triangle filled
 * with its colour, shaded by the cosine of its normal to the viewing direction. Pixels the head does
 * not cover keep the picture's background. For the lesson's pictures and exports (no GL).
 */
public final class FaceRaster {
    /** Light part of the shading: a triangle facing the viewer has its full colour, edge-on this share. */
    static final double AMBIENT = 0.45;

    private FaceRaster() { }

    /**
     * Draws the triangles of {@code pos} into {@code img}, clipped to the view's rectangle.
     *
     * @param colours one RGB per triangle, or null for skin colour everywhere
     */
    public static void draw(BufferedImage img, FaceView view, double[] pos, int[] tris, int[] colours) {
        Rectangle c = view.screen().intersection(new Rectangle(0, 0, img.getWidth(), img.getHeight()));
        if (c.isEmpty()) return;
        int w = c.width, h = c.height;
        int[] px = img.getRGB(c.x, c.y, w, h, null, 0, w);
        double[] zbuf = new double[w * h];
        Arrays.fill(zbuf, Double.NEGATIVE_INFINITY);
        TriangleRaster raster = TriangleRaster.pixels(w, h, 0);
        int n = pos.length / 3;
        double[] sx = new double[n], sy = new double[n], sz = new double[n];
        for (int v = 0; v < n; v++) {
            sx[v] = view.sx(pos, v) - c.x;
            sy[v] = view.sy(pos, v) - c.y;
            sz[v] = view.depth(pos, v) * view.scale();
        }
        for (int f = 0; f < tris.length / 3; f++) {
            int a = tris[3 * f], b = tris[3 * f + 1], d = tris[3 * f + 2];
            double area = TriangleRaster.signedArea(sx[a], sy[a], sx[b], sy[b], sx[d], sy[d]);
            // screen y points down: a front-facing (counter-clockwise) triangle has negative area
            if (area >= 0) continue;
            double shade = shade(sx, sy, sz, a, b, d);
            int rgb = colours == null ? SpaceDraw.SKIN.getRGB() : colours[f];
            int col = 0xFF000000 | scale(rgb >> 16, shade) << 16 | scale(rgb >> 8, shade) << 8 | scale(rgb, shade);
            raster.fill(sx[a], sy[a], sx[b], sy[b], sx[d], sy[d], (x, y, l0, l1, l2) -> {
                double z = l0 * sz[a] + l1 * sz[b] + l2 * sz[d];
                if (z <= zbuf[y * w + x]) return;
                zbuf[y * w + x] = z;
                px[y * w + x] = col;
            });
        }
        img.setRGB(c.x, c.y, w, h, px, 0, w);
    }

    private static int scale(int channel, double shade) {
        return (int) ((channel & 255) * shade);
    }

    /** AMBIENT + (1 − AMBIENT)·cos of the screen-space normal to the viewing direction. */
    private static double shade(double[] x, double[] y, double[] z, int a, int b, int c) {
        // screen y is down, so flip it to keep a right-handed frame with depth towards the viewer
        double ux = x[b] - x[a], uy = y[a] - y[b], uz = z[b] - z[a];
        double vx = x[c] - x[a], vy = y[a] - y[c], vz = z[c] - z[a];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
        double cos = len > 0 ? Math.abs(nz) / len : 1;
        return AMBIENT + (1 - AMBIENT) * cos;
    }
}
