package org.facefit.paint.job;

import boofcv.alg.filter.blur.BlurImageOps;
import boofcv.struct.image.GrayF32;
import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;
import org.facefit.mesh.Mesh;
import org.facefit.texture.UvRaster;

/**
 * Takes a painting made in the front portrait's frame into the face's own texture layout: every texel of every
 * triangle (its UVs) gets the surface point under it, which the front view either sees — then the texel takes B′
 * there — or not; texels B′ does not cover take the base colour (the mean of the painted skin components). The
 * painted area is feathered over {@value #FEATHER} portrait pixels inside its border so no edge shows.
 */
final class TextureBake {
    /** Feather of the painted area's border, in portrait pixels (Gaussian σ). */
    static final double FEATHER = 2.5;
    /** Depth tolerance of the visibility test, in portrait pixels. */
    static final double DEPTH_SLACK = 1.5;

    private TextureBake() {
    }

    static InterleavedU8 bake(Mesh mesh, FrontShading front, InterleavedU8 bPrime, GrayU8 painted, int[] base, int size) {
        int s = front.size;
        GrayF32 cover = new GrayF32(s, s);
        for (int i = 0; i < cover.data.length; i++) cover.data[i] = painted.data[i] != 0 ? 1 : 0;
        GrayF32 soft = BlurImageOps.gaussian(cover, null, FEATHER, (int) Math.ceil(3 * FEATHER), null);
        for (int i = 0; i < soft.data.length; i++) soft.data[i] = cover.data[i] == 0 ? 0 : Math.max(0, Math.min(1, 2 * soft.data[i] - 1));
        InterleavedU8 tex = new InterleavedU8(size, size, 4);
        for (int i = 0; i < size * size; i++) {
            for (int c = 0; c < 3; c++) tex.data[4 * i + c] = (byte) base[c];
            tex.data[4 * i + 3] = (byte) 255;
        }
        double[] p = mesh.positions(), uv = mesh.texCoords();
        int[] tri = mesh.triangles(), corners = mesh.triangleTexCoords();
        double slack = DEPTH_SLACK * front.scale;
        byte[] px = new byte[3];
        for (int t = 0; t < tri.length / 3; t++) {
            int i = tri[3 * t], j = tri[3 * t + 1], k = tri[3 * t + 2];
            UvRaster.triangle(uv, corners, t, size, size, (x, y, l0, l1, l2) -> {
                double wx = l0 * p[3 * i] + l1 * p[3 * j] + l2 * p[3 * k];
                double wy = l0 * p[3 * i + 1] + l1 * p[3 * j + 1] + l2 * p[3 * k + 1];
                double wz = l0 * p[3 * i + 2] + l1 * p[3 * j + 2] + l2 * p[3 * k + 2];
                double fx = front.x(wx), fy = front.y(wy);
                int qx = (int) Math.floor(fx), qy = (int) Math.floor(fy);
                if (qx < 0 || qy < 0 || qx >= s || qy >= s) return;
                float d = front.depth[qy * s + qx];
                if (Float.isNaN(d) || wz < d - slack) return;
                double a = bilinear(soft, fx - 0.5, fy - 0.5);
                if (a <= 0) return;
                LuminancePortrait.sample(bPrime, fx - 0.5, fy - 0.5, px, 0);
                int o = 4 * (y * size + x);
                for (int c = 0; c < 3; c++) tex.data[o + c] = (byte) Math.round(a * (px[c] & 0xFF) + (1 - a) * base[c]);
            });
        }
        return tex;
    }

    private static double bilinear(GrayF32 g, double x, double y) {
        double cx = Math.max(0, Math.min(g.width - 1, x)), cy = Math.max(0, Math.min(g.height - 1, y));
        int x1 = (int) cx, y1 = (int) cy, x2 = Math.min(g.width - 1, x1 + 1), y2 = Math.min(g.height - 1, y1 + 1);
        double fx = cx - x1, fy = cy - y1;
        return (1 - fy) * ((1 - fx) * g.get(x1, y1) + fx * g.get(x2, y1)) + fy * ((1 - fx) * g.get(x1, y2) + fx * g.get(x2, y2));
    }
}
