package org.facefit.texture;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.VertexNormals;
import org.junit.jupiter.api.Test;

/**
 * The seam between a turned face's visible side and the mirrored hidden side ({@link MirrorFill#apply}). The
 * generic head with cylindrical UVs (u from the azimuth about the vertical axis, v from the height: no
 * foreshortening at the sides), seen by a camera turned by {@link #YAW} toward +x. The texture before the step is
 * a left/right symmetric pattern of the texel's 3D point, as the photo would show it: on the visible side (+x) at
 * full exposure, on the hidden side at {@link #EXPOSURE} times that, faded into a flat fill colour where the
 * hidden side turns away ({@link HeadReprojection}'s weights). Ideal result: the hidden side is the pattern at the
 * hidden side's exposure everywhere, so the residual r = texture − EXPOSURE·pattern is ≈ 0 and smooth.
 */
class MirrorFillSeamTest {
    static final int W = 400, H = 400;
    static final double YAW = Math.toRadians(20);
    /** The hidden side's exposure relative to the visible side's (a face lit from the camera's side). */
    static final double EXPOSURE = 0.75;
    /** The flat fill of the texels that the photo does not show (0xRRGGBB). */
    static final int FILL = 0x50D2A0;
    /**
     * Largest step of the residual that the step adds between neighbouring texels around the seam, as a share of
     * the contrast between the fill and the photo (the mean residual of the fully mirrored texels before the step):
     * the change from one to the other spread over at least 10 texels, not a seam along triangle edges.
     */
    static final double SEAM_STEP_SHARE = 0.1;
    /** Mean absolute residual over the fully mirrored texels (8-bit levels): the exposure matched. */
    static final double EXPOSURE_TOL = 4;
    /** Mean absolute difference between a run and the mirrored run on the mirrored input (8-bit levels). */
    static final double SYMMETRY_TOL = 1.5;
    /**
     * Texels that two triangles cover at 3D points this fraction of the head's size apart are left out of the
     * measures: the cylindrical map folds the ears over the side of the head.
     */
    static final double FOLD = 0.02;
    /** The seam's measure covers texels whose mirror point has at least this visibility. */
    static final double SEEN_MIRROR = 0.3;

    /** A texture and what the test knows per texel. */
    record Scene(Mesh head, double[] uv, boolean[] skip, double[] normals, int[] mirror, double[][] point, double[] vis,
                 double[] visMirror, int[] before) {
    }

    @Test
    void theSeamIsSmoothAndTheExposureMatched() {
        Scene s = scene(YAW);
        int[] out = s.before().clone();
        MirrorFill.apply(new int[][] {out}, W, H, s.head(), s.uv(), s.skip(), new boolean[W * H], s.mirror(), s.normals(),
                new double[] {Math.sin(YAW), 0, Math.cos(YAW)});
        double[] rOut = residual(s, out), rBefore = residual(s, s.before());
        double jump = maxJump(s, rOut, rBefore);
        double full = 0, beforeFull = 0;
        int count = 0;
        for (int i = 0; i < W * H; i++) {
            if (s.point()[i] == null || s.point()[i][0] >= 0) continue;
            if (s.vis()[i] < 0.1 && s.visMirror()[i] >= 0.3 && s.visMirror()[i] - s.vis()[i] >= 0.35) {
                full += Math.abs(rOut[i]);
                beforeFull += Math.abs(rBefore[i]);
                count++;
            }
        }
        full /= count;
        beforeFull /= count;
        System.out.printf("mirror seam: largest residual step %.2f levels; fully mirrored texels %d, residual %.2f (before %.2f)%n",
                jump, count, full, beforeFull);
        assertTrue(count > 1000, "fully mirrored texels: " + count);
        assertTrue(beforeFull > 4 * EXPOSURE_TOL, "the hidden side before the step is the fill: " + beforeFull);
        assertTrue(full <= EXPOSURE_TOL, "mean residual of the mirrored texels " + full + " > " + EXPOSURE_TOL);
        assertTrue(jump <= SEAM_STEP_SHARE * beforeFull, "residual step across the seam " + jump + " > " + SEAM_STEP_SHARE
                + " of the contrast " + beforeFull);
    }

    @Test
    void aMirroredInputGivesTheMirroredResult() {
        Scene s = scene(YAW), t = scene(-YAW);
        int[] a = s.before().clone(), b = new int[W * H];
        for (int y = 0; y < H; y++) for (int x = 0; x < W; x++) b[y * W + x] = s.before()[y * W + (W - 1 - x)];
        MirrorFill.apply(new int[][] {a}, W, H, s.head(), s.uv(), s.skip(), new boolean[W * H], s.mirror(), s.normals(),
                new double[] {Math.sin(YAW), 0, Math.cos(YAW)});
        MirrorFill.apply(new int[][] {b}, W, H, t.head(), t.uv(), t.skip(), new boolean[W * H], t.mirror(), t.normals(),
                new double[] {-Math.sin(YAW), 0, Math.cos(YAW)});
        double diff = 0;
        int count = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                int i = y * W + x, j = y * W + (W - 1 - x);
                if (s.point()[i] == null || t.point()[j] == null) continue;
                diff += colourDistance(a[i], b[j]);
                count++;
            }
        }
        diff /= count;
        System.out.printf("mirror symmetry: mean difference %.3f levels over %d texels%n", diff, count);
        assertTrue(diff <= SYMMETRY_TOL, "run on the mirrored input differs from the mirrored run by " + diff);
    }

    /** Mean of the absolute differences of the r, g, b channels. */
    static double colourDistance(int p, int q) {
        double d = 0;
        for (int shift = 0; shift < 24; shift += 8) d += Math.abs(((p >>> shift) & 255) - ((q >>> shift) & 255));
        return d / 3;
    }

    /**
     * The largest step the mirror added between 4-neighbours i, j around the seam ({@link #hiddenSide}):
     * |r(i) − r(j)| − |r₀(i) − r₀(j)|, r the residual after the step, r₀ before it (where the surface's visibility
     * changes fast, at the jaw's rim, the photo's own fade is steep already).
     */
    static double maxJump(Scene s, double[] r, double[] r0) {
        double worst = 0;
        int where = -1;
        for (int y = 0; y + 1 < H; y++) {
            for (int x = 0; x + 1 < W; x++) {
                int i = y * W + x;
                if (!hiddenSide(s, i)) continue;
                for (int j : new int[] {i + 1, i + W}) {
                    double added = Math.abs(r[i] - r[j]) - Math.abs(r0[i] - r0[j]);
                    if (hiddenSide(s, j) && added > worst) {
                        worst = added;
                        where = i;
                    }
                }
            }
        }
        if (where >= 0) System.out.printf("largest step at texel (%d, %d), visibility %.3f, mirror's %.3f%n", where % W, where / W,
                s.vis()[where], s.visMirror()[where]);
        return worst;
    }

    /**
     * Texel on the hidden side around the seam: the photo shows the surface somewhat and its mirror clearly
     * (visibility ≥ {@link #SEEN_MIRROR}; where the mirror turns away too, both sides are fills, not this step's), and
     * whose mirror texel (the cylindrical map's mirror column) and that texel's neighbours are on the head, unfolded.
     */
    private static boolean hiddenSide(Scene s, int i) {
        if (s.point()[i] == null || s.point()[i][0] >= 0 || s.vis()[i] <= -0.2 || s.vis()[i] >= 0.6
                || s.visMirror()[i] < SEEN_MIRROR) return false;
        int x = W - 1 - i % W, y = i / W;
        for (int dy = -1; dy <= 1; dy++) {
            for (int dx = -1; dx <= 1; dx++) {
                int mx = x + dx, my = y + dy;
                if (mx < 0 || my < 0 || mx >= W || my >= H || s.point()[my * W + mx] == null) return false;
            }
        }
        return true;
    }

    /** Per texel the green channel minus EXPOSURE times the pattern's (NaN off the head). */
    static double[] residual(Scene s, int[] texture) {
        double[] r = new double[W * H];
        for (int i = 0; i < W * H; i++) {
            double[] p = s.point()[i];
            r[i] = p == null ? Double.NaN : ((texture[i] >>> 8) & 255) - EXPOSURE * pattern(p, 8);
        }
        return r;
    }

    /** A smooth pattern of the point, symmetric in x, in 8-bit levels, of the channel at {@code shift}. */
    static double pattern(double[] p, int shift) {
        double a = 150 + 25 * Math.sin(9 * p[1]) + 20 * Math.cos(7 * p[2]) + 15 * Math.cos(11 * Math.abs(p[0]));
        return shift == 16 ? a + 30 : shift == 0 ? a - 40 : a;
    }

    /** The generic head, cylindrical UVs, the texture before the step for a camera turned by {@code yaw}. */
    static Scene scene(double yaw) {
        Mesh head = EmbeddedData.genericHead();
        double[] p = head.positions(), n = VertexNormals.compute(head);
        int nv = head.vertexCount();
        Bounds box = Bounds.of(head);
        double cz = box.minZ() + box.sizeZ() / 2;
        double[] uv = new double[2 * nv];
        for (int v = 0; v < nv; v++) {
            uv[2 * v] = 0.5 + 0.45 * Math.atan2(p[3 * v], p[3 * v + 2] - cz) / Math.PI;
            uv[2 * v + 1] = 0.05 + 0.9 * (p[3 * v + 1] - box.minY()) / box.sizeY();
        }
        int[] t = head.triangles();
        boolean[] skip = new boolean[head.triangleCount()];
        for (int f = 0; f < skip.length; f++) {
            double u0 = uv[2 * t[3 * f]], u1 = uv[2 * t[3 * f + 1]], u2 = uv[2 * t[3 * f + 2]];
            skip[f] = Math.max(u0, Math.max(u1, u2)) - Math.min(u0, Math.min(u1, u2)) > 0.25; // across the back's wrap
        }
        int[] mirror = MirrorFill.mirror(head);
        double[] d = {Math.sin(yaw), 0, Math.cos(yaw)};
        double[] vv = new double[nv];
        for (int v = 0; v < nv; v++) vv[v] = n[3 * v] * d[0] + n[3 * v + 1] * d[1] + n[3 * v + 2] * d[2];
        double[][] point = new double[W * H][];
        double[] vis = new double[W * H], visMirror = new double[W * H];
        int[] before = new int[W * H];
        boolean[] folded = new boolean[W * H];
        double apart = FOLD * Math.max(box.sizeX(), Math.max(box.sizeY(), box.sizeZ()));
        for (int f = 0; f < skip.length; f++) {
            if (skip[f]) continue;
            int a = t[3 * f], b = t[3 * f + 1], c = t[3 * f + 2];
            UvRaster.triangle(uv, t, f, W, H, (x, y, b0, b1, b2) -> {
                int i = y * W + x;
                double[] q = new double[3];
                for (int k = 0; k < 3; k++) q[k] = b0 * p[3 * a + k] + b1 * p[3 * b + k] + b2 * p[3 * c + k];
                double[] o = point[i];
                if (o != null && Math.abs(o[0] - q[0]) + Math.abs(o[1] - q[1]) + Math.abs(o[2] - q[2]) > apart) folded[i] = true;
                point[i] = q;
                vis[i] = b0 * vv[a] + b1 * vv[b] + b2 * vv[c];
                visMirror[i] = b0 * vv[mirror[a]] + b1 * vv[mirror[b]] + b2 * vv[mirror[c]];
                boolean hidden = q[0] * d[0] < 0;
                double seen = Math.max(0, Math.min(1, (vis[i] - HeadReprojection.MIN_VISIBILITY)
                        / (HeadReprojection.FULL_VISIBILITY - HeadReprojection.MIN_VISIBILITY)));
                int rgb = 0xFF000000;
                for (int shift = 0; shift < 24; shift += 8) {
                    double photo = pattern(q, shift) * (hidden ? EXPOSURE : 1);
                    double fill = (FILL >>> shift) & 255;
                    rgb |= (int) Math.round(fill + seen * (photo - fill)) << shift;
                }
                before[i] = rgb;
            });
        }
        for (int i = 0; i < W * H; i++) if (folded[i]) point[i] = null;
        return new Scene(head, uv, skip, n, mirror, point, vis, visMirror, before);
    }
}
