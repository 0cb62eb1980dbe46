package org.facefit.render;

import static org.junit.jupiter.api.Assertions.*;

import java.util.List;
import org.facefit.data.EmbeddedData;
import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * {@link SceneRenderer#renderSurface(Camera, int, int, long)} keeps the surface already in its
 * framebuffer when nothing it depends on changed (frames in which only the overlays moved), and draws
 * it anew after any change of mesh data, texture, mode, colours, camera, size or framebuffer. A kept
 * frame must look exactly like a drawn one (the overlays drawn over it either way).
 */
@Tag("gl")
class SurfaceReuseGlTest {
    static final int WIDTH = 160, HEIGHT = 150;
    /** Channel difference (0..255) allowed between a kept and a drawn frame: none. */
    static final int CHANNEL_TOLERANCE = 0;

    private static OffscreenRenderer r;
    private static RenderTarget target;
    private static Mesh head;
    private Camera camera;
    private long token = 1;

    @BeforeAll
    static void open() {
        r = new OffscreenRenderer(0);
        head = EmbeddedData.genericHead();
        r.scene().setMesh(head);
        r.scene().setMode(SceneRenderer.Mode.SHADED);
        target = new RenderTarget(WIDTH, HEIGHT, 0);
    }

    @AfterAll
    static void close() {
        if (target != null) target.dispose();
        if (r != null) r.close();
    }

    @BeforeEach
    void camera() {
        camera = new Camera().preset(Camera.Preset.FRONT).fit(Bounds.of(head), WIDTH, HEIGHT);
        frame(); // whatever an earlier test left: a surface drawn from this state
    }

    /** One frame into the kept target: surface (possibly kept), then overlays; returns whether the surface was drawn. */
    private boolean frame() {
        SceneRenderer s = r.scene();
        int before = s.surfaceDraws();
        target.bind();
        assertTrue(s.renderSurface(camera, WIDTH, HEIGHT, token));
        s.renderOverlays(camera, WIDTH, HEIGHT);
        return s.surfaceDraws() > before;
    }

    @Test
    void unchangedFrameKeepsTheSurfaceAndLooksTheSame() {
        SceneRenderer s = r.scene();
        int reuses = s.surfaceReuses();
        assertFalse(frame(), "nothing changed: the surface is kept");
        assertEquals(reuses + 1, s.surfaceReuses());
        InterleavedU8 kept = target.readRgbImage();
        token++; // a new framebuffer name: must draw
        assertTrue(frame());
        assertIdentical(target.readRgbImage(), kept);
    }

    @Test
    void overlaysAloneDoNotRedrawTheSurfaceButShow() {
        SceneRenderer s = r.scene();
        Bounds b = Bounds.of(head);
        s.setPoints(List.of(new OverlayPoint(b.centreX(), b.centreY(), b.maxZ(), 0xFF0000)), 12f, true);
        assertFalse(frame(), "a new overlay point alone keeps the surface");
        InterleavedU8 kept = target.readRgbImage();
        token++;
        assertTrue(frame());
        assertIdentical(target.readRgbImage(), kept);
        int red = Rgba.toArgb(kept)[(HEIGHT / 2) * WIDTH + WIDTH / 2];
        assertEquals(0xFF0000, red & 0xFFFFFF, "the point is drawn over the kept surface");
        s.setPoints(List.of(), 12f, true);
    }

    @Test
    void everyInputOfTheSurfaceRedrawsIt() {
        SceneRenderer s = r.scene();
        camera.zoom(1.1);
        assertTrue(frame(), "camera");
        assertFalse(frame());
        head.positions()[0] += 1e-3;
        head.markPositionsChanged();
        assertTrue(frame(), "positions");
        s.setMode(SceneRenderer.Mode.TEXTURED);
        assertTrue(frame(), "mode");
        s.setMode(SceneRenderer.Mode.SHADED);
        assertTrue(frame(), "mode back");
        s.setSurfaceColor(0x808080);
        assertTrue(frame(), "surface colour");
        s.setSurfaceColor(SceneRenderer.DEFAULT_SURFACE);
        assertTrue(frame());
        s.setBackground(0x000000, 0x101010);
        assertTrue(frame(), "background");
        s.setBackground(SceneRenderer.DEFAULT_BACKGROUND_TOP, SceneRenderer.DEFAULT_BACKGROUND_BOTTOM);
        assertTrue(frame());
        s.setTexture(Rgba.fromArgb(4, 4, new int[16]));
        assertTrue(frame(), "texture");
        s.setWireframeOverlay(true);
        assertTrue(frame(), "wireframe");
        s.setWireframeOverlay(false);
        assertTrue(frame());
        s.setInteractiveLod(true);
        // the embedded head is below the level of detail's threshold, but the flag is part of the state
        assertTrue(frame(), "level of detail");
        s.setInteractiveLod(false);
        assertTrue(frame());
        assertFalse(frame(), "and kept again once nothing changes");
    }

    @Test
    void theOrdinaryRenderNeverKeeps() {
        SceneRenderer s = r.scene();
        int draws = s.surfaceDraws();
        target.bind();
        s.render(camera, WIDTH, HEIGHT);
        s.render(camera, WIDTH, HEIGHT);
        assertEquals(draws + 2, s.surfaceDraws(), "render() draws every time");
        assertTrue(frame(), "after a draw elsewhere the kept target is drawn again");
    }

    static void assertIdentical(InterleavedU8 expected, InterleavedU8 actual) {
        int[] e = Rgba.toArgb(expected), a = Rgba.toArgb(actual);
        int differing = 0;
        for (int i = 0; i < e.length; i++) {
            int d = Math.max(Math.abs(((a[i] >> 16) & 255) - ((e[i] >> 16) & 255)),
                    Math.max(Math.abs(((a[i] >> 8) & 255) - ((e[i] >> 8) & 255)), Math.abs((a[i] & 255) - (e[i] & 255))));
            if (d > CHANNEL_TOLERANCE) differing++;
        }
        assertEquals(0, differing, "pixels differing between the kept and the drawn frame");
    }
}
