package org.facefit.curve;

import java.util.Arrays;
import org.joml.Matrix3d;
import org.joml.Quaterniond;
import org.joml.Quaterniondc;
import org.joml.Vector3d;
import org.joml.Vector3dc;

/**
 * The local frame of a facial feature's curve template (FaceFit paper §4.4, Eq. 2): a centre and a
 * right-handed orthonormal orientation.
 *
 * <ul>
 *   <li>local x runs along the feature's width (for the mouth from the character's right corner
 *       {@code ch_r} to the left corner {@code ch_l}, i.e. along the head's +x);</li>
 *   <li>local y is "up" in the face plane;</li>
 *   <li>local z points out of the face.</li>
 * </ul>
 *
 * <p>Immutable. Local to world: {@code p = centre + a·X + b·Y + c·Z} for local (a, b, c).
 *
 * <p>Gauge: a parabola of Eq. 2 is planar (y and z are both proportional to 1 − (t/L)²), so a
 * rotation of the frame about its own x axis can be absorbed into (w, h) and is not determined by
 * points. {@link #fromXAxis(Vector3dc, Vector3dc, Vector3dc)} fixes it by a hint: Z is the part of
 * the out-of-face hint orthogonal to X.
 */
public final class CurveFrame {
    /** Tolerance on orthonormality of axes given to the constructor. */
    public static final double ORTHONORMAL_TOL = 1e-9;

    /** The head's own axes at the origin (+x character's left, +y up, +z forward). */
    public static final CurveFrame IDENTITY = new CurveFrame(0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1);

    private final double cx, cy, cz;
    /** Rows: X, Y, Z axes in world coordinates. */
    private final double xx, xy, xz, yx, yy, yz, zx, zy, zz;

    private CurveFrame(double cx, double cy, double cz, double xx, double xy, double xz,
                       double yx, double yy, double yz, double zx, double zy, double zz) {
        this.cx = cx; this.cy = cy; this.cz = cz;
        this.xx = xx; this.xy = xy; this.xz = xz;
        this.yx = yx; this.yy = yy; this.yz = yz;
        this.zx = zx; this.zy = zy; this.zz = zz;
        for (double v : new double[] {cx, cy, cz, xx, xy, xz, yx, yy, yz, zx, zy, zz}) {
            if (!Double.isFinite(v)) throw new IllegalArgumentException("curve frame has a non-finite entry");
        }
    }

    /**
     * A frame from a centre and three axes that must already be orthonormal and right-handed
     * (to {@link #ORTHONORMAL_TOL}).
     */
    public static CurveFrame of(Vector3dc centre, Vector3dc x, Vector3dc y, Vector3dc z) {
        double[] d = {x.dot(x) - 1, y.dot(y) - 1, z.dot(z) - 1, x.dot(y), y.dot(z), z.dot(x)};
        for (double e : d) {
            if (Math.abs(e) > ORTHONORMAL_TOL) throw new IllegalArgumentException("curve frame axes are not orthonormal");
        }
        Vector3d c = new Vector3d(x).cross(y);
        if (c.distance(z) > 1e-6) throw new IllegalArgumentException("curve frame axes are not right-handed (x × y ≠ z)");
        return new CurveFrame(centre.x(), centre.y(), centre.z(), x.x(), x.y(), x.z(), y.x(), y.y(), y.z(), z.x(), z.y(), z.z());
    }

    /** A frame from a centre and a unit quaternion: the axes are the rotated world axes. */
    public static CurveFrame of(Vector3dc centre, Quaterniondc orientation) {
        Matrix3d m = new Matrix3d().set(new Quaterniond(orientation).normalize());
        Vector3d x = m.getColumn(0, new Vector3d()), y = m.getColumn(1, new Vector3d()), z = m.getColumn(2, new Vector3d());
        return new CurveFrame(centre.x(), centre.y(), centre.z(), x.x, x.y, x.z, y.x, y.y, y.z, z.x, z.y, z.z);
    }

    /**
     * A frame whose X is {@code xAxis} normalised, whose Y is {@code outHint × X} normalised and
     * whose Z is {@code X × Y}: the out-of-face hint fixes the rotation about X (see the gauge
     * note in the class comment).
     *
     * @throws IllegalArgumentException if {@code xAxis} is zero or parallel to {@code outHint}
     */
    public static CurveFrame fromXAxis(Vector3dc centre, Vector3dc xAxis, Vector3dc outHint) {
        Vector3d x = new Vector3d(xAxis);
        if (x.length() == 0 || !Double.isFinite(x.length())) throw new IllegalArgumentException("curve frame x axis is zero");
        x.normalize();
        Vector3d y = new Vector3d(outHint).cross(x);
        if (y.length() < 1e-9) throw new IllegalArgumentException("curve frame x axis is parallel to the out-of-face hint");
        y.normalize();
        Vector3d z = new Vector3d(x).cross(y).normalize();
        return new CurveFrame(centre.x(), centre.y(), centre.z(), x.x, x.y, x.z, y.x, y.y, y.z, z.x, z.y, z.z);
    }

    public Vector3d centre(Vector3d dest) { return dest.set(cx, cy, cz); }
    public Vector3d xAxis(Vector3d dest) { return dest.set(xx, xy, xz); }
    public Vector3d yAxis(Vector3d dest) { return dest.set(yx, yy, yz); }
    public Vector3d zAxis(Vector3d dest) { return dest.set(zx, zy, zz); }

    /** The orientation as a unit quaternion (rotating world axes onto X, Y, Z). */
    public Quaterniond orientation(Quaterniond dest) {
        Matrix3d m = new Matrix3d(xx, xy, xz, yx, yy, yz, zx, zy, zz);
        return dest.setFromNormalized(m);
    }

    /** The same orientation about another centre. */
    public CurveFrame withCentre(double x, double y, double z) {
        return new CurveFrame(x, y, z, xx, xy, xz, yx, yy, yz, zx, zy, zz);
    }

    /**
     * This frame rotated by the rotation vector (rx, ry, rz) expressed in its OWN axes (angle =
     * length, radians), about its centre; used by the fitter's Gauss–Newton steps.
     */
    public CurveFrame rotatedLocal(double rx, double ry, double rz) {
        double angle = Math.sqrt(rx * rx + ry * ry + rz * rz);
        if (angle == 0) return this;
        // local rotation axis to world
        double ax = (rx * xx + ry * yx + rz * zx) / angle;
        double ay = (rx * xy + ry * yy + rz * zy) / angle;
        double az = (rx * xz + ry * yz + rz * zz) / angle;
        Quaterniond q = new Quaterniond().fromAxisAngleRad(ax, ay, az, angle);
        Vector3d x = q.transform(new Vector3d(xx, xy, xz));
        Vector3d y = q.transform(new Vector3d(yx, yy, yz));
        Vector3d z = new Vector3d(x).cross(y);
        return new CurveFrame(cx, cy, cz, x.x, x.y, x.z, y.x, y.y, y.z, z.x, z.y, z.z);
    }

    /** Local (a, b, c) to world, written into dest[off..off+2]. */
    public void toWorld(double a, double b, double c, double[] dest, int off) {
        dest[off] = cx + a * xx + b * yx + c * zx;
        dest[off + 1] = cy + a * xy + b * yy + c * zy;
        dest[off + 2] = cz + a * xz + b * yz + c * zz;
    }

    /** A local direction (no translation) to world, written into dest[off..off+2]. */
    public void directionToWorld(double a, double b, double c, double[] dest, int off) {
        dest[off] = a * xx + b * yx + c * zx;
        dest[off + 1] = a * xy + b * yy + c * zy;
        dest[off + 2] = a * xz + b * yz + c * zz;
    }

    /** World point (px, py, pz) to local (a, b, c), written into dest[off..off+2]. */
    public void toLocal(double px, double py, double pz, double[] dest, int off) {
        double dx = px - cx, dy = py - cy, dz = pz - cz;
        dest[off] = dx * xx + dy * xy + dz * xz;
        dest[off + 1] = dx * yx + dy * yy + dz * yz;
        dest[off + 2] = dx * zx + dy * zy + dz * zz;
    }

    /** Largest difference of centre coordinates or axis components between two frames. */
    public double maxDifference(CurveFrame o) {
        double[] a = components(), b = o.components();
        double m = 0;
        for (int i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
        return m;
    }

    private double[] components() {
        return new double[] {cx, cy, cz, xx, xy, xz, yx, yy, yz, zx, zy, zz};
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof CurveFrame f && Arrays.equals(components(), f.components());
    }

    @Override
    public int hashCode() { return Arrays.hashCode(components()); }

    @Override
    public String toString() {
        return String.format("CurveFrame[centre (%.6g, %.6g, %.6g), X (%.4f, %.4f, %.4f), Y (%.4f, %.4f, %.4f), Z (%.4f, %.4f, %.4f)]",
                cx, cy, cz, xx, xy, xz, yx, yy, yz, zx, zy, zz);
    }
}
