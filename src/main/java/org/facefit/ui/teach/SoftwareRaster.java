package org.facefit.ui.teach;

import java.awt.image.BufferedImage;

import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;
import org.facefit.image.TriangleRaster;
import java.util.Arrays;

/**
 * A small z-buffered rasterizer of the textured head in an orthographic front view (x right, y up,
 * looking down −z), for the stepper's 2D canvas and headless exports (no GL needed).
 */
final class SoftwareRaster {
    private SoftwareRaster() { }

    /**
     * Draws the triangles into {@code img} within the view; texture sampled bilinearly at the per-vertex
     * {@code uv} (v up), shaded by the normal's z for depth cues. Back-facing triangles are skipped.
     */
    static void drawTextured(BufferedImage img, View2D view, double[] pos, int[] tris, double[] uv, InterleavedU8 tex) {
        int w = img.getWidth(), h = img.getHeight();
        int[] out = new int[w * h];
        drawTextured(out, w, h, 0, 0, view, pos, tris, uv, tex);
        img.setRGB(0, 0, w, h, out, 0, w);
    }

    /**
     * Draws into {@code out} (w by h ARGB, row-major; untouched pixels stay 0 = transparent) whose
     * top-left pixel is screen pixel (offX, offY) of the view.
     */
    static void drawTextured(int[] out, int w, int h, int offX, int offY, View2D view, double[] pos, int[] tris, double[] uv, InterleavedU8 tex) {
        double[] zbuf = new double[w * h];
        int[] texPx = Rgba.toArgb(tex);
        int tw = tex.width, th = tex.height;
        Arrays.fill(zbuf, Double.NEGATIVE_INFINITY);
        TriangleRaster raster = TriangleRaster.pixels(w, h, 0);
        for (int f = 0; f < tris.length / 3; f++) {
            int a = tris[3 * f], b = tris[3 * f + 1], c = tris[3 * f + 2];
            double ax = view.sx(pos[3 * a]) - offX, ay = view.sy(pos[3 * a + 1]) - offY;
            double bx = view.sx(pos[3 * b]) - offX, by = view.sy(pos[3 * b + 1]) - offY;
            double cx = view.sx(pos[3 * c]) - offX, cy = view.sy(pos[3 * c + 1]) - offY;
            double area = TriangleRaster.signedArea(ax, ay, bx, by, cx, cy);
            // screen y points down, so a counter-clockwise (front-facing) triangle has negative area here
            if (area >= 0) continue;
            double shade = shade(pos, a, b, c);
            raster.fill(ax, ay, bx, by, cx, cy, (x, y, l0, l1, l2) -> {
                double z = l0 * pos[3 * a + 2] + l1 * pos[3 * b + 2] + l2 * pos[3 * c + 2];
                if (z <= zbuf[y * w + x]) return;
                zbuf[y * w + x] = z;
                double u = l0 * uv[2 * a] + l1 * uv[2 * b] + l2 * uv[2 * c];
                double v = l0 * uv[2 * a + 1] + l1 * uv[2 * b + 1] + l2 * uv[2 * c + 1];
                int rgb = bilinear(texPx, tw, th, u * tw - 0.5, (1 - v) * th - 0.5);
                int r = (int) (((rgb >> 16) & 255) * shade), g = (int) (((rgb >> 8) & 255) * shade), bl = (int) ((rgb & 255) * shade);
                out[y * w + x] = 0xFF000000 | r << 16 | g << 8 | bl;
            });
        }
    }

    /** Bilinear sample (clamped at the edges) of ARGB pixels at pixel coordinates (x, y), pixel centres at integers. */
    static int bilinear(int[] px, int w, int h, double x, double y) {
        if (!(x >= 0)) x = 0;
        if (!(y >= 0)) y = 0;
        if (x > w - 1) x = w - 1;
        if (y > h - 1) y = h - 1;
        int x0 = (int) x, y0 = (int) y, x1 = Math.min(w - 1, x0 + 1), y1 = Math.min(h - 1, y0 + 1);
        double fx = x - x0, fy = y - y0;
        int a = px[y0 * w + x0], b = px[y0 * w + x1], c = px[y1 * w + x0], d = px[y1 * w + x1];
        int out = 0;
        for (int shift = 0; shift <= 16; shift += 8) {
            double top = ((a >> shift) & 255) * (1 - fx) + ((b >> shift) & 255) * fx;
            double bot = ((c >> shift) & 255) * (1 - fx) + ((d >> shift) & 255) * fx;
            out |= ((int) Math.round(top * (1 - fy) + bot * fy)) << shift;
        }
        return out;
    }

    private static double shade(double[] p, int a, int b, int c) {
        double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1], uz = p[3 * b + 2] - p[3 * a + 2];
        double vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1], vz = p[3 * c + 2] - p[3 * a + 2];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
        double cos = len > 0 ? Math.max(0, nz / len) : 1;
        return 0.55 + 0.45 * cos;
    }
}
