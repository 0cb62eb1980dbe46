package org.facefit.render;

import org.facefit.mesh.Bounds;
import org.joml.Matrix4f;
import org.joml.Vector3d;
import org.joml.Vector3f;

/**
 * An orbiting perspective camera around a target point, in the head's convention: +x the character's
 * left, +y up, +z out of the face; units decimetres. Pure maths (JOML), no OpenGL, so it is tested headless.
 *
 * <p>The eye sits at {@code target + distance * (sin(yaw) cos(pitch), sin(pitch), cos(yaw) cos(pitch))}:
 * yaw 0, pitch 0 looks at the face from the front; yaw +90° looks from the character's left
 * ({@link Preset#LEFT_SIDE}). Up is always +y (pitch is clamped short of the poles).
 *
 * <p>Window coordinates, as in AWT: x to the right, y downwards, origin at the top-left corner.
 */
public final class Camera {

    /** The standard views. */
    public enum Preset {
        /** Face on, from +z. */
        FRONT(0, 0),
        /** From the character's left (+x), looking along -x. */
        LEFT_SIDE(90, 0),
        /** Halfway between front and the character's left, slightly from above. */
        THREE_QUARTER(40, 12),
        /** From behind (-z). */
        BACK(180, 0),
        /** From the character's right (-x), looking along +x. */
        RIGHT_SIDE(-90, 0),
        /** From above, as steep as the pitch limit allows (the face towards the bottom of the view). */
        TOP(0, 89);

        private final double yawDeg;
        private final double pitchDeg;

        Preset(double yawDeg, double pitchDeg) {
            this.yawDeg = yawDeg;
            this.pitchDeg = pitchDeg;
        }

        public double yawDegrees() { return yawDeg; }
        public double pitchDegrees() { return pitchDeg; }
    }

    /** Pitch stays this far (radians) from ±90° so that the +y up vector never becomes degenerate. */
    static final double PITCH_LIMIT = Math.toRadians(89);
    /** Distances never go below this (decimetres). */
    static final double MIN_DISTANCE = 1e-3;
    /** {@link #fit} leaves this much room around the bounding sphere. */
    static final double FIT_MARGIN = 1.1;
    /** What {@link #fit(Bounds)} frames for an empty box (a mesh without finite vertices): the unit cube about the origin. */
    static final Bounds EMPTY_SCENE = new Bounds(-0.5, -0.5, -0.5, 0.5, 0.5, 0.5);

    private final Vector3d target = new Vector3d();
    private double yaw;
    private double pitch;
    private double distance = 5;
    private double fovY = Math.toRadians(30);
    private double sceneRadius = 1.5;
    private boolean orthographic;

    public Camera() {
    }

    /** A copy of {@code other}. */
    public Camera(Camera other) {
        set(other);
    }

    public Camera set(Camera o) {
        target.set(o.target);
        yaw = o.yaw;
        pitch = o.pitch;
        distance = o.distance;
        fovY = o.fovY;
        sceneRadius = o.sceneRadius;
        orthographic = o.orthographic;
        return this;
    }

    /** A camera on {@code preset} fitted to {@code bounds}. */
    public static Camera of(Preset preset, Bounds bounds) {
        return new Camera().preset(preset).fit(bounds);
    }

    /** Sets the vertical field of view in degrees (1..170). */
    public Camera perspective(double fovYDegrees) {
        if (!(fovYDegrees >= 1 && fovYDegrees <= 170)) throw new IllegalArgumentException(
                "field of view must be 1..170 degrees, got " + fovYDegrees);
        fovY = Math.toRadians(fovYDegrees);
        return this;
    }

    /**
     * Orthographic (parallel) projection instead of perspective: the view shows, at every depth, the
     * extent that the perspective view shows at the target's depth, so fit, pan and zoom keep working.
     */
    public Camera orthographic(boolean on) {
        orthographic = on;
        return this;
    }

    public boolean isOrthographic() { return orthographic; }

    /** Turns to a preset's yaw and pitch; target and distance stay. */
    public Camera preset(Preset p) {
        yaw = Math.toRadians(p.yawDeg);
        pitch = Math.toRadians(p.pitchDeg);
        return this;
    }

    /** Rotates the eye around the target by the given angles (radians); pitch is clamped. */
    public Camera orbit(double dYaw, double dPitch) {
        yaw += dYaw;
        pitch = Math.max(-PITCH_LIMIT, Math.min(PITCH_LIMIT, pitch + dPitch));
        return this;
    }

    /** Moves eye and target together along the view's right and up axes (model units). */
    public Camera pan(double right, double up) {
        Vector3d r = right(new Vector3d());
        Vector3d u = up(new Vector3d());
        target.fma(right, r).fma(up, u);
        return this;
    }

    /**
     * Pans by a mouse drag of {@code (dx, dy)} pixels in a viewport {@code height} pixels high, so that
     * the point at the target's depth follows the mouse (window y is downwards).
     */
    public Camera panPixels(double dx, double dy, int height) {
        double unitsPerPixel = 2 * distance * Math.tan(fovY / 2) / Math.max(1, height);
        return pan(-dx * unitsPerPixel, dy * unitsPerPixel);
    }

    /** Dollies towards the target: the distance is multiplied by {@code factor} (&lt; 1 comes closer). */
    public Camera zoom(double factor) {
        if (!(factor > 0) || !Double.isFinite(factor)) throw new IllegalArgumentException("zoom factor must be positive, got " + factor);
        distance = Math.max(MIN_DISTANCE, distance * factor);
        return this;
    }

    /**
     * Zooms by {@code factor} (as {@link #zoom}) about window pixel {@code (x, y)} of a viewport
     * {@code width} by {@code height} (AWT: y down): whatever lies under that pixel stays under it. The
     * target's depth plane is seen {@code 2 distance tan(fov/2)} high in both projections; with {@code o} the
     * offset from the target of the plane's point under the pixel, the distance is multiplied by {@code f}
     * and eye and target move by {@code (1 - f) o} across the view. In perspective that moves the eye along
     * the pixel's ray (forward {@code (1 - f) distance}, sideways {@code (1 - f) o}), so every point of the
     * ray stays on it, at any depth; in orthographic projection the ray is parallel to the view direction
     * and the view's extent scales with the distance, so every point of it stays too.
     */
    public Camera zoomAt(double factor, double x, double y, int width, int height) {
        if (!(factor > 0) || !Double.isFinite(factor)) throw new IllegalArgumentException("zoom factor must be positive, got " + factor);
        int w = Math.max(1, width), h = Math.max(1, height);
        double halfH = distance * Math.tan(fovY / 2), halfW = halfH * w / h;
        double ndcX = 2 * x / w - 1, ndcY = 1 - 2 * y / h;
        double before = distance;
        zoom(factor);
        double keep = 1 - distance / before; // the factor actually applied, after the minimum distance
        return pan(keep * ndcX * halfW, keep * ndcY * halfH);
    }

    /** Aims at the centre of {@code b} and backs off until its bounding sphere fills the view; keeps yaw and pitch. */
    public Camera fit(Bounds b) {
        if (b.isEmpty()) b = EMPTY_SCENE;
        target.set(b.centreX(), b.centreY(), b.centreZ());
        sceneRadius = Math.max(b.radius(), MIN_DISTANCE);
        // The sphere touches the view cone when sin(fov/2) = r / distance; the vertical fov is the
        // narrower one for every window wider than tall.
        distance = FIT_MARGIN * sceneRadius / Math.sin(fovY / 2);
        return this;
    }

    /**
     * Like {@link #fit(Bounds)}, but for a viewport {@code width} by {@code height}: in a window taller
     * than wide the horizontal field of view is the narrower one and decides the distance.
     */
    public Camera fit(Bounds b, int width, int height) {
        fit(b);
        double aspect = (double) Math.max(1, width) / Math.max(1, height);
        double halfH = Math.atan(Math.tan(fovY / 2) * aspect);   // horizontal half-angle
        double half = Math.min(fovY / 2, halfH);
        distance = FIT_MARGIN * sceneRadius / Math.sin(half);
        return this;
    }

    public Camera target(double x, double y, double z) {
        target.set(x, y, z);
        return this;
    }

    public Camera distance(double d) {
        if (!(d > 0)) throw new IllegalArgumentException("distance must be positive, got " + d);
        distance = Math.max(MIN_DISTANCE, d);
        return this;
    }

    public Camera angles(double yawRadians, double pitchRadians) {
        yaw = yawRadians;
        pitch = Math.max(-PITCH_LIMIT, Math.min(PITCH_LIMIT, pitchRadians));
        return this;
    }

    public double yaw() { return yaw; }
    public double pitch() { return pitch; }
    public double distance() { return distance; }
    public double fovYDegrees() { return Math.toDegrees(fovY); }
    public Vector3d target(Vector3d dest) { return dest.set(target); }

    /** The unit vector from the target towards the eye. */
    public Vector3d backward(Vector3d dest) {
        double cp = Math.cos(pitch);
        return dest.set(Math.sin(yaw) * cp, Math.sin(pitch), Math.cos(yaw) * cp);
    }

    public Vector3d eye(Vector3d dest) {
        return backward(dest).mul(distance).add(target);
    }

    /** The view's right axis in model space (unit). */
    public Vector3d right(Vector3d dest) {
        return dest.set(Math.cos(yaw), 0, -Math.sin(yaw));
    }

    /** The view's up axis in model space (unit), perpendicular to the viewing direction. */
    public Vector3d up(Vector3d dest) {
        Vector3d b = backward(new Vector3d());
        Vector3d r = right(new Vector3d());
        return b.cross(r, dest).normalize();
    }

    /** Near clip plane distance: close enough for zooming in, far enough to keep depth precision. */
    public double near() {
        return Math.max(distance - 4 * sceneRadius, distance * 0.02);
    }

    public double far() {
        return distance + 4 * sceneRadius;
    }

    /** World-to-eye matrix. */
    public Matrix4f viewMatrix(Matrix4f dest) {
        Vector3d e = eye(new Vector3d());
        return dest.setLookAt((float) e.x, (float) e.y, (float) e.z,
                (float) target.x, (float) target.y, (float) target.z, 0f, 1f, 0f);
    }

    /** Eye-to-clip matrix for a viewport {@code width} by {@code height} (OpenGL depth range -1..1). */
    public Matrix4f projectionMatrix(int width, int height, Matrix4f dest) {
        float aspect = (float) Math.max(1, width) / Math.max(1, height);
        if (orthographic) {
            float halfH = (float) (distance * Math.tan(fovY / 2)), halfW = halfH * aspect;
            return dest.setOrtho(-halfW, halfW, -halfH, halfH, (float) near(), (float) far());
        }
        return dest.setPerspective((float) fovY, aspect, (float) near(), (float) far());
    }

    /** Projection × view. */
    public Matrix4f viewProjection(int width, int height, Matrix4f dest) {
        Matrix4f view = viewMatrix(new Matrix4f());
        return projectionMatrix(width, height, dest).mul(view);
    }

    /**
     * The model-space ray through window pixel {@code (x, y)} (AWT convention: y down) of a viewport
     * {@code width} by {@code height}, for picking (JOML's {@code Matrix4f.unprojectRay}).
     */
    public Ray unproject(double x, double y, int width, int height) {
        Matrix4f vp = viewProjection(width, height, new Matrix4f());
        Vector3f origin = new Vector3f();
        Vector3f dir = new Vector3f();
        vp.unprojectRay((float) x, (float) (height - y), new int[] {0, 0, width, height}, origin, dir);
        return new Ray(origin, dir);
    }

    /**
     * Projects a model-space point to window coordinates (AWT: y down) into {@code dest}; {@code dest.z}
     * is the window depth 0..1.
     */
    public Vector3f project(double x, double y, double z, int width, int height, Vector3f dest) {
        Matrix4f vp = viewProjection(width, height, new Matrix4f());
        vp.project((float) x, (float) y, (float) z, new int[] {0, 0, width, height}, dest);
        dest.y = height - dest.y;
        return dest;
    }

    @Override
    public String toString() {
        return String.format("Camera[target (%.3f, %.3f, %.3f), yaw %.1f°, pitch %.1f°, distance %.3f, fov %.1f°%s]",
                target.x, target.y, target.z, Math.toDegrees(yaw), Math.toDegrees(pitch), distance, Math.toDegrees(fovY),
                orthographic ? ", orthographic" : "");
    }
}
