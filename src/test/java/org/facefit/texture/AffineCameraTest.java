package org.facefit.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** The affine camera fit: exact on points a known affine camera took, none for coplanar points. */
class AffineCameraTest {
    /** Pixels: the fit of exact data reproduces it to rounding. */
    static final double TOLERANCE_PX = 1e-7;
    static final int W = 640, H = 480, N = 50;

    @Test
    void recoversAKnownCameraAndItsViewingDirection() {
        // rows: a turn of 20° about y, scaled by 100 px per unit, shifted into the image
        double c = Math.cos(Math.toRadians(20)), s = Math.sin(Math.toRadians(20));
        double[] r1 = {100 * c, 0, 100 * s, 320}, r2 = {0, -100, 0, 240};
        Random random = new Random(3);
        double[] pos = new double[3 * N], uv = new double[2 * N], normals = new double[3 * N];
        boolean[] all = new boolean[N];
        for (int v = 0; v < N; v++) {
            for (int k = 0; k < 3; k++) pos[3 * v + k] = random.nextDouble() * 2 - 1;
            double px = r1[0] * pos[3 * v] + r1[1] * pos[3 * v + 1] + r1[2] * pos[3 * v + 2] + r1[3];
            double py = r2[0] * pos[3 * v] + r2[1] * pos[3 * v + 1] + r2[2] * pos[3 * v + 2] + r2[3];
            uv[2 * v] = px / W;
            uv[2 * v + 1] = 1 - py / H;
            normals[3 * v + 2] = 1;
            all[v] = true;
        }
        AffineCamera camera = AffineCamera.fit(pos, uv, all, normals, W, H);
        assertNotNull(camera);
        for (int v = 0; v < N; v++) {
            assertEquals(uv[2 * v] * W, camera.px(pos, v), TOLERANCE_PX);
            assertEquals((1 - uv[2 * v + 1]) * H, camera.py(pos, v), TOLERANCE_PX);
        }
        // the direction toward the camera: the image rows' null space, (−sin 20°, 0, cos 20°), facing the normals
        double[] d = camera.viewDirection();
        assertEquals(-s, d[0], 1e-9);
        assertEquals(0, d[1], 1e-9);
        assertEquals(c, d[2], 1e-9);
        assertEquals(c, camera.visibility(normals, 0), 1e-9);
    }

    @Test
    void coplanarPointsHaveNoCamera() {
        double[] pos = new double[3 * N], uv = new double[2 * N], normals = new double[3 * N];
        boolean[] all = new boolean[N];
        Random random = new Random(4);
        for (int v = 0; v < N; v++) {
            pos[3 * v] = random.nextDouble();
            pos[3 * v + 1] = random.nextDouble();
            uv[2 * v] = pos[3 * v];
            uv[2 * v + 1] = pos[3 * v + 1];
            normals[3 * v + 2] = 1;
            all[v] = true;
        }
        assertNull(AffineCamera.fit(pos, uv, all, normals, W, H));
    }
}
