package org.facefit.mesh;

/**
 * An axis-aligned bounding box of the finite vertex positions (NaN/Inf coordinates are skipped).
 * Empty (no finite vertex) boxes have {@link #isEmpty()} true and NaN extents.
 */
public record Bounds(double minX, double minY, double minZ, double maxX, double maxY, double maxZ) {

    /** The box of the mesh's finite vertices. */
    public static Bounds of(Mesh mesh) {
        return of(mesh.positions());
    }

    /** The box of flat #V by 3 positions, skipping vertices with a non-finite coordinate. */
    public static Bounds of(double[] positions) {
        double[] lo = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
        double[] hi = {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        boolean any = false;
        for (int i = 0; i + 2 < positions.length; i += 3) {
            double x = positions[i], y = positions[i + 1], z = positions[i + 2];
            if (!Double.isFinite(x) || !Double.isFinite(y) || !Double.isFinite(z)) continue;
            any = true;
            lo[0] = Math.min(lo[0], x); lo[1] = Math.min(lo[1], y); lo[2] = Math.min(lo[2], z);
            hi[0] = Math.max(hi[0], x); hi[1] = Math.max(hi[1], y); hi[2] = Math.max(hi[2], z);
        }
        if (!any) return new Bounds(Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN);
        return new Bounds(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
    }

    public boolean isEmpty() { return Double.isNaN(minX); }
    public double sizeX() { return maxX - minX; }
    public double sizeY() { return maxY - minY; }
    public double sizeZ() { return maxZ - minZ; }
    /** The centre as {x, y, z}. */
    public double[] centre() { return new double[] {(minX + maxX) / 2, (minY + maxY) / 2, (minZ + maxZ) / 2}; }
    /** The length of the box's diagonal (0 for a single point). */
    public double diagonal() { return Math.sqrt(sizeX() * sizeX() + sizeY() * sizeY() + sizeZ() * sizeZ()); }

    @Override
    public String toString() {
        return String.format(java.util.Locale.ROOT, "[%.6g, %.6g, %.6g] .. [%.6g, %.6g, %.6g]", minX, minY, minZ, maxX, maxY, maxZ);
    }
}
