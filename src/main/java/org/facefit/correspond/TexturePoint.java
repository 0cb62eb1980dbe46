package org.facefit.correspond;

/**
 * A sub-pixel point on the texture image, in pixels of the texture: x to the right, y down, the
 * origin at the top-left corner of the top-left pixel (so pixel (i, j) covers [i, i+1) × [j, j+1)
 * and its centre is (i + 0.5, j + 0.5)).
 */
public record TexturePoint(double x, double y) {
    public TexturePoint {
        if (!Double.isFinite(x) || !Double.isFinite(y)) throw new IllegalArgumentException("texture point must be finite: " + x + ", " + y);
    }

    /** Whether the point lies on the image of the given size (edges included). */
    public boolean isInside(int width, int height) {
        return x >= 0 && y >= 0 && x <= width && y <= height;
    }

    /** OBJ-style texture coordinate u = x / width. */
    public double u(int width) { return x / width; }

    /** OBJ-style texture coordinate v = 1 - y / height (v up). */
    public double v(int height) { return 1 - y / height; }

    /** The point (1 - t)·this + t·other. */
    public TexturePoint lerp(TexturePoint other, double t) {
        return new TexturePoint(x + t * (other.x - x), y + t * (other.y - y));
    }
}
