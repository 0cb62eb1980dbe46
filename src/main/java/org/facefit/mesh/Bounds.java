package org.facefit.mesh;

import java.util.Locale;

/**
 * An axis-aligned box in model space (decimetres), e.g. of a mesh's finite vertex positions
 * (NaN/Inf coordinates are skipped). The one bounding-box type of the program: the core uses it for
 * sizes and tolerances, the renderer's camera fits its view to it.
 *
 * <p>Either a box with {@code min ≤ max} on every axis (a single point is a box of size 0), or
 * {@linkplain #EMPTY empty} (no finite vertex: all six coordinates NaN, {@link #isEmpty()} true, NaN
 * sizes and centre). Anything else is rejected by the constructor.
 */
public record Bounds(double minX, double minY, double minZ, double maxX, double maxY, double maxZ) {
    /** The box of no point. */
    public static final Bounds EMPTY = new Bounds(Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN);

    public Bounds {
        boolean empty = Double.isNaN(minX) && Double.isNaN(minY) && Double.isNaN(minZ) && Double.isNaN(maxX) && Double.isNaN(maxY)
                && Double.isNaN(maxZ);
        if (!empty && !(minX <= maxX && minY <= maxY && minZ <= maxZ)) {
            throw new IllegalArgumentException("invalid bounds: min (" + minX + ", " + minY + ", " + minZ
                    + ") max (" + maxX + ", " + maxY + ", " + maxZ + ")");
        }
    }

    /** The box of the mesh's finite vertices ({@link #EMPTY} when there is none). */
    public static Bounds of(Mesh mesh) {
        return of(mesh.positions());
    }

    /** The box of flat #V by 3 positions, skipping vertices with a non-finite coordinate. */
    public static Bounds of(double[] positions) {
        double x0 = Double.POSITIVE_INFINITY, y0 = x0, z0 = x0;
        double x1 = Double.NEGATIVE_INFINITY, y1 = x1, z1 = x1;
        boolean any = false;
        for (int i = 0; i + 2 < positions.length; i += 3) {
            double x = positions[i], y = positions[i + 1], z = positions[i + 2];
            if (!Double.isFinite(x) || !Double.isFinite(y) || !Double.isFinite(z)) continue;
            any = true;
            x0 = Math.min(x0, x); y0 = Math.min(y0, y); z0 = Math.min(z0, z);
            x1 = Math.max(x1, x); y1 = Math.max(y1, y); z1 = Math.max(z1, z);
        }
        return any ? new Bounds(x0, y0, z0, x1, y1, z1) : EMPTY;
    }

    public boolean isEmpty() { return Double.isNaN(minX); }
    public double sizeX() { return maxX - minX; }
    public double sizeY() { return maxY - minY; }
    public double sizeZ() { return maxZ - minZ; }
    public double centreX() { return 0.5 * (minX + maxX); }
    public double centreY() { return 0.5 * (minY + maxY); }
    public double centreZ() { return 0.5 * (minZ + maxZ); }
    /** The centre as {x, y, z}. */
    public double[] centre() { return new double[] {centreX(), centreY(), centreZ()}; }
    /** The length of the box's diagonal (0 for a single point). */
    public double diagonal() { return Math.sqrt(sizeX() * sizeX() + sizeY() * sizeY() + sizeZ() * sizeZ()); }
    /** Half the diagonal: the radius of the sphere through the corners. */
    public double radius() { return 0.5 * diagonal(); }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "[%.6g, %.6g, %.6g] .. [%.6g, %.6g, %.6g]", minX, minY, minZ, maxX, maxY, maxZ);
    }
}
