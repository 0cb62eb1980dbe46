package org.facefit.image;

/**
 * Scan conversion of a triangle on an integer grid: the one rasteriser of FaceFit, used for the
 * texture fill ({@code texture.UvRaster}, pixel centres in UV space), the scanner's cylinder view
 * ({@code scanner.CylinderRasterizer}, lattice points in (θ, row) space) and the teaching stepper's
 * software view ({@code ui.teach.SoftwareRaster}).
 *
 * <p>Grid point (x, y), x and y integers, sits at the continuous position (x + offset, y + offset):
 * offset ½ for pixel centres, 0 for lattice points. A point is covered when its barycentric
 * coordinates (λ0, λ1, λ2) with respect to the vertices a, b, c are all ≥ −edgeEps; a small positive
 * tolerance makes a point on an edge shared by two triangles covered by both.
 *
 * <p>Calling order: 1. {@code new TriangleRaster(...)} for one grid (bounds, offset, tolerance),
 * 2. {@link #fill} per triangle. The λ are computed as λ1 = ((p − a) × (c − a))·det⁻¹,
 * λ2 = ((b − a) × (p − a))·det⁻¹, λ0 = 1 − λ1 − λ2 with det = (b − a) × (c − a), so either winding
 * works; callers that cull back faces test {@link #signedArea} first.
 */
public final class TriangleRaster {
    /** Grid offset of pixel centres: pixel (x, y) is the unit square [x, x + 1) × [y, y + 1). */
    public static final double PIXEL_CENTRES = 0.5;
    /** Grid offset of lattice points: grid point (x, y) is the position (x, y). */
    public static final double LATTICE = 0;

    private static final long LIMIT = 1L << 30;

    private final int xMin, xMax, yMin, yMax;
    private final double offset, edgeEps;

    /** Receives one covered grid point and its barycentric coordinates. */
    @FunctionalInterface
    public interface Visitor {
        void visit(int x, int y, double l0, double l1, double l2);
    }

    /**
     * A raster over the grid points x ∈ [xMin, xMax], y ∈ [yMin, yMax] (inclusive, within ±2^30; a
     * column index that wraps around a cylinder passes the whole range its triangles can reach).
     */
    public TriangleRaster(int xMin, int xMax, int yMin, int yMax, double offset, double edgeEps) {
        if (!(edgeEps >= 0)) throw new IllegalArgumentException("edgeEps " + edgeEps + " must be >= 0");
        for (long bound : new long[] {xMin, xMax, yMin, yMax}) {
            if (Math.abs(bound) > LIMIT) throw new IllegalArgumentException("grid bound " + bound + " beyond ±2^30");
        }
        this.xMin = xMin;
        this.xMax = xMax;
        this.yMin = yMin;
        this.yMax = yMax;
        this.offset = offset;
        this.edgeEps = edgeEps;
    }

    /** A raster of the pixel centres of a {@code width} × {@code height} image. */
    public static TriangleRaster pixels(int width, int height, double edgeEps) {
        return new TriangleRaster(0, width - 1, 0, height - 1, PIXEL_CENTRES, edgeEps);
    }

    /** Twice the signed area (b − a) × (c − a): positive for a counter-clockwise triangle in a y-up frame. */
    public static double signedArea(double ax, double ay, double bx, double by, double cx, double cy) {
        return (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
    }

    /**
     * Visits, row by row, the grid points covered by triangle (a, b, c). A degenerate (zero-area) or
     * non-finite triangle visits nothing.
     */
    public void fill(double ax, double ay, double bx, double by, double cx, double cy, Visitor visitor) {
        double det = signedArea(ax, ay, bx, by, cx, cy);
        if (!(Math.abs(det) > 0) || !Double.isFinite(det)) return;
        int x0 = clampedFloor(Math.min(ax, Math.min(bx, cx)) - offset, xMin, xMax);
        int x1 = clampedCeil(Math.max(ax, Math.max(bx, cx)) - offset, xMin, xMax);
        int y0 = clampedFloor(Math.min(ay, Math.min(by, cy)) - offset, yMin, yMax);
        int y1 = clampedCeil(Math.max(ay, Math.max(by, cy)) - offset, yMin, yMax);
        double inv = 1 / det;
        for (int y = y0; y <= y1; y++) {
            double py = y + offset;
            for (int x = x0; x <= x1; x++) {
                double px = x + offset;
                double l1 = ((px - ax) * (cy - ay) - (cx - ax) * (py - ay)) * inv;
                double l2 = ((bx - ax) * (py - ay) - (px - ax) * (by - ay)) * inv;
                double l0 = 1 - l1 - l2;
                if (l0 >= -edgeEps && l1 >= -edgeEps && l2 >= -edgeEps) visitor.visit(x, y, l0, l1, l2);
            }
        }
    }

    private static int clampedFloor(double v, int min, int max) {
        double f = Math.floor(v);
        return (int) Math.max(min, Math.min(max + 1.0, f));
    }

    private static int clampedCeil(double v, int min, int max) {
        double c = Math.ceil(v);
        return (int) Math.min(max, Math.max(min - 1.0, c));
    }
}
