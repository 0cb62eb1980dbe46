package org.facefit.render;

import org.joml.Matrix4f;
import org.joml.Vector3d;

/** The camera of one frame as the passes of {@link SceneRenderer} use it: view, projection, their product and the eye. */
final class ViewMatrices {
    final Matrix4f view = new Matrix4f();
    final Matrix4f proj = new Matrix4f();
    final Matrix4f viewProj = new Matrix4f();
    final Vector3d eye = new Vector3d();
    int width;
    int height;

    /** Takes {@code camera} for a viewport of {@code width × height} pixels. */
    void set(Camera camera, int width, int height) {
        this.width = width;
        this.height = height;
        camera.eye(eye);
        camera.viewMatrix(view);
        camera.projectionMatrix(width, height, proj);
        proj.mul(view, viewProj);
    }
}
