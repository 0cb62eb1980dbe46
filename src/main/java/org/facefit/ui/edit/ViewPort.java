package org.facefit.ui.edit;

import java.util.function.IntSupplier;
import org.facefit.render.Camera;
import org.facefit.render.Ray;
import org.joml.Vector3f;

/**
 * The 3D view as the controllers see it: a camera and a size in component pixels (AWT: y down).
 * In the app the size follows the canvas; in tests it is fixed.
 */
public final class ViewPort {
    private final Camera camera;
    private final IntSupplier width, height;

    public ViewPort(Camera camera, IntSupplier width, IntSupplier height) {
        this.camera = camera;
        this.width = width;
        this.height = height;
    }

    public static ViewPort fixed(Camera camera, int width, int height) {
        return new ViewPort(camera, () -> width, () -> height);
    }

    public Camera camera() { return camera; }
    public int width() { return Math.max(1, width.getAsInt()); }
    public int height() { return Math.max(1, height.getAsInt()); }

    public Ray ray(double x, double y) {
        return camera.unproject(x, y, width(), height());
    }

    /** Window position (x, y, depth 0..1) of a model-space point. */
    public Vector3f project(double x, double y, double z) {
        return camera.project(x, y, z, width(), height(), new Vector3f());
    }

    /** Model units per pixel at the camera target's depth. */
    public double unitsPerPixel() {
        return 2 * camera.distance() * Math.tan(Math.toRadians(camera.fovYDegrees()) / 2) / height();
    }
}
