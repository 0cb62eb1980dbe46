package org.facefit.ui;

import org.joml.Matrix4f;
import org.joml.Vector3f;

/**
 * The view's camera: orbits a target point at a distance (yaw about +y, pitch about the camera's x
 * axis), pans the target in the view plane, zooms by changing the distance. Head conventions: +y up,
 * +z out of the face, so yaw 0 looks at the face from the front.
 *
 * <p>A stop-gap for the shared {@code org.facefit.render.Camera}; the matrices are reused fields.
 */
public final class OrbitCamera {
    /** Vertical field of view. */
    static final float FOV_Y = (float) Math.toRadians(30);
    private static final float MIN_PITCH = (float) Math.toRadians(-89), MAX_PITCH = (float) Math.toRadians(89);

    private final Vector3f target = new Vector3f();
    private float yaw, pitch, distance = 5f;
    private float fitRadius = 1f;
    private final Vector3f fitCentre = new Vector3f();
    private final Matrix4f view = new Matrix4f(), projection = new Matrix4f();

    /** Frames a bounding sphere and looks from the front. */
    public void fit(Vector3f centre, float radius) {
        fitCentre.set(centre);
        fitRadius = Math.max(radius, 1e-6f);
        reset();
    }

    /** Back to the fitted front view. */
    public void reset() {
        yaw = 0;
        pitch = 0;
        refit();
    }

    /** Keeps the direction, recentres and frames the fitted sphere. */
    public void refit() {
        target.set(fitCentre);
        // The bounding sphere of a head is loose around it: frame 85 % of it.
        distance = fitRadius / (float) Math.sin(FOV_Y / 2) * 0.85f;
    }

    public void front() { yaw = 0; pitch = 0; refit(); }
    /** The character's left side (+x). */
    public void side() { yaw = (float) Math.toRadians(90); pitch = 0; refit(); }
    public void threeQuarter() { yaw = (float) Math.toRadians(45); pitch = (float) Math.toRadians(10); refit(); }

    /** Rotates by pixel deltas; one view height = 180°. */
    public void orbit(float dxPixels, float dyPixels, int viewHeight) {
        float k = (float) Math.PI / Math.max(1, viewHeight);
        yaw -= dxPixels * k;
        pitch = Math.max(MIN_PITCH, Math.min(MAX_PITCH, pitch + dyPixels * k));
    }

    /** Moves the target so the point under the mouse follows it. */
    public void pan(float dxPixels, float dyPixels, int viewHeight) {
        float worldPerPixel = 2f * distance * (float) Math.tan(FOV_Y / 2) / Math.max(1, viewHeight);
        Matrix4f inv = new Matrix4f(view(new Matrix4f())).invert();
        Vector3f right = inv.getColumn(0, new Vector3f()).normalize();
        Vector3f up = inv.getColumn(1, new Vector3f()).normalize();
        target.fma(-dxPixels * worldPerPixel, right).fma(dyPixels * worldPerPixel, up);
    }

    /** Wheel notches: positive zooms out. */
    public void zoom(double notches) {
        distance = (float) Math.max(fitRadius * 0.05, Math.min(fitRadius * 50, distance * Math.pow(1.1, notches)));
    }

    public Matrix4f view(Matrix4f dest) {
        Vector3f eye = eye(new Vector3f());
        return dest.setLookAt(eye.x, eye.y, eye.z, target.x, target.y, target.z, 0, 1, 0);
    }

    public Matrix4f projection(int width, int height, Matrix4f dest) {
        float near = Math.max(distance - 3 * fitRadius, distance * 0.01f);
        float far = distance + 3 * fitRadius;
        return dest.setPerspective(FOV_Y, Math.max(1, width) / (float) Math.max(1, height), near, far);
    }

    public Vector3f eye(Vector3f dest) {
        float cp = (float) Math.cos(pitch);
        return dest.set((float) Math.sin(yaw) * cp, (float) Math.sin(pitch), (float) Math.cos(yaw) * cp)
                .mul(distance).add(target);
    }

    public float yawDegrees() { return (float) Math.toDegrees(yaw); }
    public float pitchDegrees() { return (float) Math.toDegrees(pitch); }
    public float distance() { return distance; }
    Matrix4f viewMatrix() { return view(view); }
    Matrix4f projectionMatrix(int w, int h) { return projection(w, h, projection); }
}
