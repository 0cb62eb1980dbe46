package org.facefit.render;

import static org.junit.jupiter.api.Assertions.*;

import org.facefit.mesh.Bounds;
import org.joml.Vector3d;
import org.joml.Vector3f;
import org.junit.jupiter.api.Test;

class CameraTest {
    /** Float matrices: window coordinates agree to this many pixels. */
    static final double TOL_PIXEL = 1e-2;
    /** Model-space distances (decimetres) from float maths. */
    static final double TOL_MODEL = 1e-4;
    static final double TOL_ANGLE = 1e-9;
    static final int W = 640;
    static final int H = 480;
    static final Bounds HEAD_LIKE = new Bounds(-0.8, -1.2, -1.0, 0.8, 1.2, 1.0);

    @Test
    void frontPresetLooksAlongMinusZAtTheBoxCentre() {
        Camera c = Camera.of(Camera.Preset.FRONT, HEAD_LIKE);
        Vector3d eye = c.eye(new Vector3d());
        assertEquals(0, eye.x, TOL_MODEL);
        assertEquals(0, eye.y, TOL_MODEL);
        assertTrue(eye.z > HEAD_LIKE.maxZ(), "eye in front of the face: " + eye);
        Vector3f centre = c.project(0, 0, 0, W, H, new Vector3f());
        assertEquals(W / 2.0, centre.x, TOL_PIXEL);
        assertEquals(H / 2.0, centre.y, TOL_PIXEL);
    }

    @Test
    void frontViewShowsTheCharactersLeftOnTheRightAndUpAtTheTop() {
        Camera c = Camera.of(Camera.Preset.FRONT, HEAD_LIKE);
        Vector3f left = c.project(0.5, 0, 0, W, H, new Vector3f());
        Vector3f up = c.project(0, 0.5, 0, W, H, new Vector3f());
        assertTrue(left.x > W / 2.0 + 1, "character's left (+x) on the image's right: " + left);
        assertTrue(up.y < H / 2.0 - 1, "+y towards the top (small window y): " + up);
    }

    @Test
    void leftSideViewShowsTheFaceOnTheImagesLeft() {
        Camera c = Camera.of(Camera.Preset.LEFT_SIDE, HEAD_LIKE);
        Vector3d eye = c.eye(new Vector3d());
        assertTrue(eye.x > HEAD_LIKE.maxX(), "eye on the character's left (+x): " + eye);
        assertEquals(0, eye.z, TOL_MODEL);
        Vector3f nose = c.project(0, 0, 0.5, W, H, new Vector3f());
        assertTrue(nose.x < W / 2.0 - 1, "the face (+z) points left in the image: " + nose);
    }

    @Test
    void fitKeepsEveryCornerOfTheBoxInsideTheViewForEachPreset() {
        for (Camera.Preset p : Camera.Preset.values()) {
            Camera c = Camera.of(p, HEAD_LIKE);
            for (int i = 0; i < 8; i++) {
                double x = (i & 1) == 0 ? HEAD_LIKE.minX() : HEAD_LIKE.maxX();
                double y = (i & 2) == 0 ? HEAD_LIKE.minY() : HEAD_LIKE.maxY();
                double z = (i & 4) == 0 ? HEAD_LIKE.minZ() : HEAD_LIKE.maxZ();
                Vector3f w = c.project(x, y, z, W, H, new Vector3f());
                assertTrue(w.x >= 0 && w.x <= W && w.y >= 0 && w.y <= H, p + " corner " + i + " outside: " + w);
                assertTrue(w.z > 0 && w.z < 1, p + " corner " + i + " clipped by near/far: depth " + w.z);
            }
        }
    }

    @Test
    void fitForATallViewportKeepsTheBoxInsideHorizontally() {
        int w = 200, h = 600;
        Camera c = new Camera().preset(Camera.Preset.FRONT).fit(HEAD_LIKE, w, h);
        Camera wide = new Camera().preset(Camera.Preset.FRONT).fit(HEAD_LIKE, h, w);
        assertEquals(Camera.of(Camera.Preset.FRONT, HEAD_LIKE).distance(), wide.distance(), TOL_MODEL, "a wide viewport fits as fit(bounds)");
        assertTrue(c.distance() > wide.distance(), "a tall viewport backs off further");
        // The bounding sphere's horizontal extreme at the target's depth stays inside.
        Vector3f edge = c.project(HEAD_LIKE.radius(), 0, 0, w, h, new Vector3f());
        assertTrue(edge.x <= w && edge.x >= w / 2.0, "sphere edge inside: " + edge);
    }

    @Test
    void anEmptyBoxIsFramedAsTheUnitCubeAboutTheOrigin() {
        Camera empty = Camera.of(Camera.Preset.FRONT, Bounds.EMPTY);
        Camera cube = Camera.of(Camera.Preset.FRONT, new Bounds(-0.5, -0.5, -0.5, 0.5, 0.5, 0.5));
        assertEquals(cube.distance(), empty.distance(), TOL_MODEL);
        assertEquals(0, empty.target(new Vector3d()).length(), TOL_MODEL);
    }

    @Test
    void unprojectOfAProjectedPointGivesARayThroughIt() {
        Camera c = Camera.of(Camera.Preset.THREE_QUARTER, HEAD_LIKE).orbit(0.3, -0.2).pan(0.1, -0.05).zoom(0.8);
        double[][] pts = {{0.3, 0.4, 0.9}, {-0.7, -1.0, 0.2}, {0, 0, 0}};
        for (double[] p : pts) {
            Vector3f w = c.project(p[0], p[1], p[2], W, H, new Vector3f());
            Ray r = c.unproject(w.x, w.y, W, H);
            assertEquals(1.0, r.direction().length(), TOL_MODEL);
            assertTrue(distanceToRay(r, p) < TOL_MODEL, "ray misses the point by " + distanceToRay(r, p));
        }
    }

    @Test
    void unprojectOfTheCentrePixelLooksFromTheEyeAtTheTarget() {
        Camera c = Camera.of(Camera.Preset.LEFT_SIDE, HEAD_LIKE);
        Ray r = c.unproject(W / 2.0, H / 2.0, W, H);
        Vector3d back = c.backward(new Vector3d());
        assertEquals(-back.x, r.direction().x(), TOL_MODEL);
        assertEquals(-back.y, r.direction().y(), TOL_MODEL);
        assertEquals(-back.z, r.direction().z(), TOL_MODEL);
        assertTrue(distanceToRay(r, new double[] {0, 0, 0}) < TOL_MODEL);
    }

    @Test
    void panPixelsMakesTheSceneFollowTheMouse() {
        Camera c = Camera.of(Camera.Preset.THREE_QUARTER, HEAD_LIKE);
        Vector3d t = c.target(new Vector3d());
        c.panPixels(40, -25, H);
        Vector3f moved = c.project(t.x, t.y, t.z, W, H, new Vector3f());
        assertEquals(W / 2.0 + 40, moved.x, TOL_PIXEL * 10);
        assertEquals(H / 2.0 - 25, moved.y, TOL_PIXEL * 10);
    }

    @Test
    void zoomScalesTheDistanceAndOrbitClampsThePitch() {
        Camera c = Camera.of(Camera.Preset.FRONT, HEAD_LIKE);
        double d = c.distance();
        c.zoom(0.5);
        assertEquals(0.5 * d, c.distance(), TOL_MODEL);
        c.orbit(0.25, 10);
        assertEquals(Camera.PITCH_LIMIT, c.pitch(), TOL_ANGLE);
        assertEquals(0.25, c.yaw(), TOL_ANGLE);
        assertThrows(IllegalArgumentException.class, () -> c.zoom(0));
        // Up stays perpendicular to the viewing direction, also near the pole.
        assertEquals(0, c.up(new Vector3d()).dot(c.backward(new Vector3d())), TOL_MODEL);
    }

    @Test
    void viewMatrixMapsTheEyeToTheOrigin() {
        Camera c = Camera.of(Camera.Preset.THREE_QUARTER, HEAD_LIKE);
        Vector3d e = c.eye(new Vector3d());
        Vector3f inEye = c.viewMatrix(new org.joml.Matrix4f()).transformPosition(new Vector3f((float) e.x, (float) e.y, (float) e.z));
        assertEquals(0, inEye.length(), TOL_MODEL);
    }

    private static double distanceToRay(Ray r, double[] p) {
        Vector3d o = new Vector3d(r.origin().x(), r.origin().y(), r.origin().z());
        Vector3d d = new Vector3d(r.direction().x(), r.direction().y(), r.direction().z());
        Vector3d op = new Vector3d(p[0], p[1], p[2]).sub(o);
        double t = op.dot(d);
        return op.sub(d.mul(t, new Vector3d())).length();
    }

    /** Wheel zooms in and out, one notch and several. */
    static final double[] ZOOM_FACTORS = {0.5, 1 / 1.1, 1.1, 3};
    /** Off-centre pixels, near each corner and at the centre. */
    static final double[][] PIXELS = {{100, 80}, {600, 60}, {50, 430}, {560, 400}, {W / 2.0, H / 2.0}};
    /** A plain zoom about the centre moves an off-centre point at least this many pixels (the test is not vacuous). */
    static final double MIN_DRIFT_PIXELS = 10;

    @Test
    void zoomAtKeepsThePointUnderTheCursorInPerspectiveAndOrthographic() {
        for (boolean ortho : new boolean[] {false, true}) {
            for (Camera.Preset p : new Camera.Preset[] {Camera.Preset.FRONT, Camera.Preset.THREE_QUARTER, Camera.Preset.TOP}) {
                for (double f : ZOOM_FACTORS) {
                    for (double[] px : PIXELS) {
                        Camera c = Camera.of(p, HEAD_LIKE).orthographic(ortho);
                        c.orbit(0.3, -0.2).pan(0.2, -0.1);
                        Vector3d onPlane = pointOnTargetPlane(c, px[0], px[1]);
                        double d0 = c.distance();
                        Camera plain = new Camera(c).zoom(f);
                        c.zoomAt(f, px[0], px[1], W, H);
                        String what = (ortho ? "orthographic " : "perspective ") + p + " ×" + f + " at " + px[0] + "," + px[1];
                        assertEquals(d0 * f, c.distance(), 1e-9 * d0, what + ": the distance as a plain zoom");
                        Vector3f after = c.project(onPlane.x, onPlane.y, onPlane.z, W, H, new Vector3f());
                        assertEquals(px[0], after.x, TOL_PIXEL, what);
                        assertEquals(px[1], after.y, TOL_PIXEL, what);
                        Vector3f drifted = plain.project(onPlane.x, onPlane.y, onPlane.z, W, H, new Vector3f());
                        boolean centre = px[0] == W / 2.0 && px[1] == H / 2.0;
                        if (!centre) {
                            assertTrue(Math.hypot(drifted.x - px[0], drifted.y - px[1]) > MIN_DRIFT_PIXELS, what + ": plain zoom drifts");
                        }
                    }
                }
            }
        }
    }

    /** Points along the cursor's ray in front of the target plane, as fractions of the eye's distance. */
    static final double[] RAY_DEPTHS = {0.85, 0.95, 1.05};

    @Test
    void zoomAtKeepsEveryDepthUnderTheCursor() {
        for (boolean ortho : new boolean[] {false, true}) {
            for (double depth : RAY_DEPTHS) {
                Camera c = Camera.of(Camera.Preset.THREE_QUARTER, HEAD_LIKE).orthographic(ortho);
                Vector3d onPlane = pointOnTargetPlane(c, 120, 90);
                Vector3d eye = c.eye(new Vector3d());
                // In perspective the ray leaves the eye; in orthographic it runs parallel to the view direction.
                Vector3d along = ortho ? new Vector3d(c.backward(new Vector3d())).negate() : new Vector3d(onPlane).sub(eye).normalize();
                Vector3d start = ortho ? new Vector3d(onPlane).fma(-c.distance(), along) : eye;
                Vector3d p = new Vector3d(start).fma(depth * start.distance(onPlane), along);
                c.zoomAt(0.6, 120, 90, W, H);
                Vector3f after = c.project(p.x, p.y, p.z, W, H, new Vector3f());
                String what = (ortho ? "orthographic" : "perspective") + " at depth " + depth;
                assertEquals(120, after.x, TOL_PIXEL, what);
                assertEquals(90, after.y, TOL_PIXEL, what);
            }
        }
    }

    /** Where the ray through pixel {@code (x, y)} meets the plane through the target perpendicular to the view. */
    static Vector3d pointOnTargetPlane(Camera c, double x, double y) {
        Ray r = c.unproject(x, y, W, H);
        Vector3d o = new Vector3d(r.origin()), d = new Vector3d(r.direction()).normalize();
        Vector3d n = c.backward(new Vector3d()), t = c.target(new Vector3d());
        double s = new Vector3d(t).sub(o).dot(n) / d.dot(n);
        return o.fma(s, d);
    }
}
