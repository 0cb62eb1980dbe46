package org.facefit.render;

import java.util.Objects;
import org.facefit.mesh.Mesh;
import org.joml.Matrix4f;

/**
 * Everything a surface draw of {@link SceneRenderer} depends on: the framebuffer it went into
 * ({@code target}), its size, the camera, the mesh (by identity) and the count of surface data writes,
 * the style, the background and the level of detail. Two equal keys draw the same pixels.
 */
record SurfaceKey(long target, int width, int height, Matrix4f view, Matrix4f proj, Mesh mesh, long writes,
                  SceneRenderer.Mode mode, boolean wire, int wireColor, float wireWidth, int surfaceColor,
                  int backgroundTop, int backgroundBottom, boolean lod, boolean culling, boolean scalars) {
    @Override
    public boolean equals(Object o) {
        return o instanceof SurfaceKey k && target == k.target && width == k.width && height == k.height
                && view.equals(k.view) && proj.equals(k.proj) && mesh == k.mesh && writes == k.writes
                && mode == k.mode && wire == k.wire && wireColor == k.wireColor && wireWidth == k.wireWidth
                && surfaceColor == k.surfaceColor && backgroundTop == k.backgroundTop && backgroundBottom == k.backgroundBottom
                && lod == k.lod && culling == k.culling && scalars == k.scalars;
    }

    @Override
    public int hashCode() {
        return Objects.hash(target, width, height, writes);
    }
}
