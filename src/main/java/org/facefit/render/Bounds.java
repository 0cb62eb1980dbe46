package org.facefit.render;

import org.facefit.mesh.Mesh;

/** An axis-aligned box in model space (decimetres), e.g. of a mesh, for {@link Camera#fit(Bounds)}. */
public record Bounds(double minX, double minY, double minZ, double maxX, double maxY, double maxZ) {

    public Bounds {
        if (!(minX <= maxX && minY <= maxY && minZ <= maxZ)) {
            throw new IllegalArgumentException("empty or invalid bounds: min (" + minX + ", " + minY + ", " + minZ
                    + ") max (" + maxX + ", " + maxY + ", " + maxZ + ")");
        }
    }

    /** The box around every vertex of {@code mesh}; a mesh with no vertices gives the unit cube about the origin. */
    public static Bounds of(Mesh mesh) {
        double[] p = mesh.positions();
        if (p.length == 0) return new Bounds(-0.5, -0.5, -0.5, 0.5, 0.5, 0.5);
        double x0 = Double.POSITIVE_INFINITY, y0 = x0, z0 = x0;
        double x1 = Double.NEGATIVE_INFINITY, y1 = x1, z1 = x1;
        for (int i = 0; i < p.length; i += 3) {
            x0 = Math.min(x0, p[i]);
            x1 = Math.max(x1, p[i]);
            y0 = Math.min(y0, p[i + 1]);
            y1 = Math.max(y1, p[i + 1]);
            z0 = Math.min(z0, p[i + 2]);
            z1 = Math.max(z1, p[i + 2]);
        }
        return new Bounds(x0, y0, z0, x1, y1, z1);
    }

    public double centerX() { return 0.5 * (minX + maxX); }
    public double centerY() { return 0.5 * (minY + maxY); }
    public double centerZ() { return 0.5 * (minZ + maxZ); }

    /** Half the diagonal: the radius of the sphere through the corners. */
    public double radius() {
        double dx = maxX - minX, dy = maxY - minY, dz = maxZ - minZ;
        return 0.5 * Math.sqrt(dx * dx + dy * dy + dz * dz);
    }
}
