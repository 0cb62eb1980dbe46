package org.facefit.render;

import static org.lwjgl.opengl.GL33C.*;

import org.joml.Vector3f;

/**
 * The surface pass of {@link SceneRenderer}: the lit, textured, wireframe or heat-mapped mesh, depth
 * tested, from one shader source ({@link Shaders#SURFACE_VS}, {@link Shaders#SURFACE_FS}) over the
 * streams of {@link SurfaceGeometry}. The plain variant of the source (no wireframe, no per-triangle
 * values) draws the shared vertices; the full one the per-corner vertices.
 *
 * <p>Lights are fixed to the camera: a key light from the upper right front and a weaker fill from the
 * left (Lambert), with a Blinn-Phong highlight from the key.
 */
final class SurfacePass {
    /** Key light from the upper right front, fill from the left, in view space. */
    private static final Vector3f KEY_DIR = new Vector3f(0.45f, 0.55f, 0.70f).normalize();
    private static final Vector3f FILL_DIR = new Vector3f(-0.75f, -0.05f, 0.45f).normalize();
    /** The wire colour of {@link SceneRenderer.Mode#WIREFRAME}. */
    private static final int WIREFRAME_ONLY_COLOR = 0xD8E0F0;

    private ShaderProgram full;
    /** Without wireframe and per-triangle colours: no discard, so early depth tests. */
    private ShaderProgram plain;

    void init() {
        full = new ShaderProgram("surface", Shaders.SURFACE_VS, null, Shaders.SURFACE_FS);
        plain = new ShaderProgram("plain surface", Shaders.plain(Shaders.SURFACE_VS), null, Shaders.plain(Shaders.SURFACE_FS));
    }

    /** Draws the synced {@code geometry} with style {@code s}; {@code interactiveLod} and {@code culling} for the shared vertices. */
    void draw(ViewMatrices m, SurfaceStyle s, SurfaceGeometry geometry, SurfaceTexture texture, boolean interactiveLod, boolean culling) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        boolean ix = geometry.drewIndexed();
        ShaderProgram p = ix ? plain : full;
        p.use();
        p.set("uView", m.view);
        p.set("uProj", m.proj);
        boolean textured = s.mode == SceneRenderer.Mode.TEXTURED && texture.present() && geometry.mesh().hasTexCoords();
        p.set("uMode", s.mode == SceneRenderer.Mode.WIREFRAME ? 2 : (textured ? 1 : 0));
        p.set("uHasTexture", textured);
        p.set("uTexture", 0);
        p.set("uColorMap", 1);
        p.set("uWireOverlay", s.wireframeOverlay);
        p.setRgb("uWireColor", s.mode == SceneRenderer.Mode.WIREFRAME ? WIREFRAME_ONLY_COLOR : s.wireColor);
        p.set("uWireWidth", s.wireWidth);
        p.set("uHasScalars", geometry.hasScalars());
        p.set("uScalarRange", geometry.scalarMin(), geometry.scalarMax());
        p.setRgb("uBaseColor", s.surfaceColor);
        p.set("uKeyDir", KEY_DIR.x, KEY_DIR.y, KEY_DIR.z);
        p.set("uFillDir", FILL_DIR.x, FILL_DIR.y, FILL_DIR.z);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture.texture());
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, geometry.colorMapTexture());
        glActiveTexture(GL_TEXTURE0);
        if (ix) geometry.indexed().draw(m, interactiveLod, culling);
        else geometry.drawCorners();
    }

    void delete() {
        full.delete();
        plain.delete();
    }
}
