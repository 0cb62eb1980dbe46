package org.facefit.paint.job;

import boofcv.struct.image.GrayU8;

/**
 * An ellipse fitted to a point cloud by its mean and covariance: the semi-axes are {@code k} standard deviations
 * along the covariance's eigenvectors (k = 2 holds a uniformly filled ellipse, whose SD along an axis is half the
 * semi-axis), widened by a margin in pixels.
 *
 * @param cx centre x
 * @param cy centre y
 * @param a  semi-axis along the angle
 * @param b  semi-axis across it
 * @param angle direction of {@code a}, radians from +x
 */
public record Ellipse(double cx, double cy, double a, double b, double angle) {
    /** The covariance ellipse of the points (x, y interleaved), {@code k} SD plus {@code margin} pixels. */
    public static Ellipse fit(double[] xy, double k, double margin) {
        int n = xy.length / 2;
        if (n < 3) throw new IllegalArgumentException("an ellipse needs 3 points, got " + n);
        double mx = 0, my = 0;
        for (int i = 0; i < n; i++) {
            mx += xy[2 * i];
            my += xy[2 * i + 1];
        }
        mx /= n;
        my /= n;
        double sxx = 0, syy = 0, sxy = 0;
        for (int i = 0; i < n; i++) {
            double dx = xy[2 * i] - mx, dy = xy[2 * i + 1] - my;
            sxx += dx * dx;
            syy += dy * dy;
            sxy += dx * dy;
        }
        sxx /= n;
        syy /= n;
        sxy /= n;
        double tr = sxx + syy, det = sxx * syy - sxy * sxy, disc = Math.sqrt(Math.max(0, tr * tr / 4 - det));
        double l1 = tr / 2 + disc, l2 = Math.max(0, tr / 2 - disc);
        double angle = 0.5 * Math.atan2(2 * sxy, sxx - syy);
        return new Ellipse(mx, my, k * Math.sqrt(l1) + margin, k * Math.sqrt(l2) + margin, angle);
    }

    /** Whether (x, y) lies inside. */
    public boolean contains(double x, double y) {
        return radius(x, y) <= 1;
    }

    /** The ellipse radius of (x, y): 0 at the centre, 1 on the border, 2 on the ellipse twice the size. */
    public double radius(double x, double y) {
        double c = Math.cos(angle), s = Math.sin(angle), dx = x - cx, dy = y - cy;
        double u = (c * dx + s * dy) / a, v = (-s * dx + c * dy) / Math.max(b, 1e-9);
        return Math.sqrt(u * u + v * v);
    }

    /** The pixels of a {@code w} × {@code h} mask whose centres lie inside (1), the others 0. */
    public GrayU8 mask(int w, int h) {
        GrayU8 m = new GrayU8(w, h);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) if (contains(x + 0.5, y + 0.5)) m.data[y * w + x] = 1;
        return m;
    }
}
