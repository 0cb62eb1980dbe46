package org.facefit.scanner;

import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;
import org.facefit.image.TriangleRaster;

/**
 * What a rotating-arm scanner sees of a textured mesh: the cylindrical range map and 360° texture.
 * Each triangle is rasterised in cylinder coordinates (column u = θ·steps/2π, row v) around the
 * vertical axis x = z = 0; every covered sample gets the exact radius where the horizontal ray from
 * the axis at (θ, y) meets the triangle's plane, and the largest radius wins (a z-buffer in cylinder
 * space: the scanner looks inwards and sees the outermost surface). The colour is the texture sampled
 * at the UV interpolated with the triangle's (θ, y) barycentric coordinates. The samples are the
 * lattice points (column, row) of {@link TriangleRaster}.
 */
public final class CylinderRasterizer {
    /** A small tolerance so that samples exactly on a shared edge (the midline at θ = 0) are not lost. */
    private static final double EDGE_EPS = 1e-9;

    private CylinderRasterizer() {
    }

    /**
     * @param positions  #V × 3 positions in mm in the scanner frame (y up, axis through x = z = 0)
     * @param triangles  #F × 3 vertex indices
     * @param texCoords  #T × 2 (u, v up) or null
     * @param cornerUv   #F × 3 indices into texCoords or null
     * @param texture    the texture image or null (colours are then mid grey)
     */
    public static CylindricalScan render(double[] positions, int[] triangles, double[] texCoords, int[] cornerUv,
                                         InterleavedU8 texture, int steps, int rows, double yMinMm, double yMaxMm) {
        CylindricalScan scan = new CylindricalScan(steps, rows, yMinMm, yMaxMm);
        double dy = (yMaxMm - yMinMm) / rows;
        double[] u = new double[3], v = new double[3], p = new double[9], uv = new double[6];
        boolean textured = texture != null && texCoords != null && cornerUv != null;
        // columns reach from −steps/2 to 3·steps/2 once a triangle is unwrapped across θ = ±π
        TriangleRaster raster = new TriangleRaster(-steps, 2 * steps, 0, rows - 1, TriangleRaster.LATTICE, EDGE_EPS);
        for (int t = 0; t < triangles.length / 3; t++) {
            double umax = -Double.MAX_VALUE;
            for (int k = 0; k < 3; k++) {
                int vi = triangles[3 * t + k];
                p[3 * k] = positions[3 * vi];
                p[3 * k + 1] = positions[3 * vi + 1];
                p[3 * k + 2] = positions[3 * vi + 2];
                u[k] = Math.atan2(p[3 * k], p[3 * k + 2]) / (2 * Math.PI) * steps;
                v[k] = (yMaxMm - p[3 * k + 1]) / dy - 0.5;
                umax = Math.max(umax, u[k]);
                if (textured) {
                    int ti = cornerUv[3 * t + k];
                    uv[2 * k] = texCoords[2 * ti];
                    uv[2 * k + 1] = texCoords[2 * ti + 1];
                }
            }
            // Unwrap across θ = ±π so that the triangle is contiguous in u.
            for (int k = 0; k < 3; k++) if (u[k] < umax - steps / 2.0) u[k] += steps;
            double umin = Math.min(u[0], Math.min(u[1], u[2]));
            umax = Math.max(u[0], Math.max(u[1], u[2]));
            if (umax - umin > steps / 2.0) continue; // the triangle surrounds the axis: nothing a radius can describe
            double area = (u[1] - u[0]) * (v[2] - v[0]) - (u[2] - u[0]) * (v[1] - v[0]);
            if (Math.abs(area) < 1e-12) continue;
            // Plane of the triangle: n·x = d.
            double ax = p[3] - p[0], ay = p[4] - p[1], az = p[5] - p[2];
            double bx = p[6] - p[0], by = p[7] - p[1], bz = p[8] - p[2];
            double nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
            double d = nx * p[0] + ny * p[1] + nz * p[2];
            double rmax = Math.max(Math.hypot(p[0], p[2]), Math.max(Math.hypot(p[3], p[5]), Math.hypot(p[6], p[8])));
            double norm = Math.sqrt(nx * nx + ny * ny + nz * nz);
            raster.fill(u[0], v[0], u[1], v[1], u[2], v[2], (c, r, w0, w1, w2) -> {
                int step = Math.floorMod(c, steps);
                double theta = 2 * Math.PI * step / steps;
                double sx = Math.sin(theta), cz = Math.cos(theta);
                double y = yMaxMm - (r + 0.5) * dy;
                double den = nx * sx + nz * cz;
                double rad;
                if (Math.abs(den) > 1e-12 * norm) {
                    rad = (d - ny * y) / den;
                } else {
                    rad = w0 * Math.hypot(p[0], p[2]) + w1 * Math.hypot(p[3], p[5]) + w2 * Math.hypot(p[6], p[8]);
                }
                // The distance from the axis is convex, so on the triangle it is at most a vertex's.
                rad = Math.min(rad, rmax);
                if (!(rad > 0)) return;
                double old = scan.radius(step, r);
                if (!Double.isNaN(old) && old >= rad) return;
                int color = 0x808080;
                if (textured) {
                    color = Rgba.sampleUv(texture, w0 * uv[0] + w1 * uv[2] + w2 * uv[4], w0 * uv[1] + w1 * uv[3] + w2 * uv[5]);
                }
                scan.set(step, r, rad, color);
            });
        }
        return scan;
    }
}
