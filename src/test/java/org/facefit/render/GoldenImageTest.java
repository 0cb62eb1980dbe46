package org.facefit.render;

import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.List;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** The embedded head rendered offscreen (Mesa) and compared with committed golden images ({@link GoldenImages}). */
@Tag("gl")
class GoldenImageTest {
    static final int SIZE = 256;
    private static OffscreenRenderer renderer;
    private static Mesh head;
    private static InterleavedU8 photo;

    @BeforeAll
    static void open() throws IOException {
        renderer = new OffscreenRenderer();
        head = EmbeddedData.genericHead();
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            photo = ImageFiles.read(in, EmbeddedData.PHOTO_PNG);
        }
    }

    @AfterAll
    static void close() {
        if (renderer != null) renderer.close();
    }

    @BeforeEach
    void reset() {
        SceneRenderer s = renderer.scene();
        s.setMesh(head);
        s.setTexture((InterleavedU8) null);
        s.setMode(SceneRenderer.Mode.SHADED);
        s.setWireframeOverlay(false);
        s.clearTriangleScalars();
        s.setPoints(List.of(), 9, true);
        s.setPolylines(List.of());
    }

    private static Camera view(Camera.Preset p) {
        return Camera.of(p, Bounds.of(head));
    }

    @Test
    void shadedFront() throws IOException {
        GoldenImages.assertMatches("head-shaded-front", renderer.render(view(Camera.Preset.FRONT), SIZE, SIZE));
    }

    @Test
    void texturedThreeQuarter() throws IOException {
        renderer.scene().setTexture(photo);
        renderer.scene().setMode(SceneRenderer.Mode.TEXTURED);
        GoldenImages.assertMatches("head-textured-three-quarter", renderer.render(view(Camera.Preset.THREE_QUARTER), SIZE, SIZE));
    }

    @Test
    void wireframeLeftSide() throws IOException {
        renderer.scene().setMode(SceneRenderer.Mode.WIREFRAME);
        GoldenImages.assertMatches("head-wireframe-left-side", renderer.render(view(Camera.Preset.LEFT_SIDE), SIZE, SIZE));
    }

    @Test
    void overlaysOnShadedFront() throws IOException {
        SceneRenderer s = renderer.scene();
        s.setWireframeOverlay(true);
        // Heat-map by triangle height, markers on every 400th vertex, and a closed ring at mid height.
        float[] values = new float[head.triangleCount()];
        for (int f = 0; f < values.length; f++) values[f] = (float) head.y(head.vertex(f, 0));
        Bounds b = Bounds.of(head);
        s.setTriangleScalars(values, (float) b.minY(), (float) b.maxY(), ColorMap.BLUE_WHITE_RED);
        List<OverlayPoint> pts = new ArrayList<>();
        for (int v = 0; v < head.vertexCount(); v += 400) pts.add(new OverlayPoint(head.x(v), head.y(v), head.z(v), 0x20E020, v));
        s.setPoints(pts, 8, false);
        double[] ring = new double[3 * 48];
        for (int i = 0; i < 48; i++) {
            double a = 2 * Math.PI * i / 48;
            ring[3 * i] = b.centreX() + 0.3 * Math.cos(a);
            ring[3 * i + 1] = b.centreY() + 0.3 * Math.sin(a);
            ring[3 * i + 2] = b.maxZ() + 0.05;
        }
        s.setPolylines(List.of(new Polyline(ring, 0xFFD000, 3f, true, true)));
        GoldenImages.assertMatches("head-overlays-front", renderer.render(view(Camera.Preset.FRONT), SIZE, SIZE));
    }
}
