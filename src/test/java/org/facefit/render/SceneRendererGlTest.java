package org.facefit.render;

import static org.junit.jupiter.api.Assertions.*;

import java.util.List;
import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.joml.Vector3f;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * Behaviour of {@link SceneRenderer} on real OpenGL (Mesa, offscreen), with a unit square facing the
 * camera so that each expectation has a simple, independent reason.
 */
@Tag("gl")
class SceneRendererGlTest {
    static final int SIZE = 96;
    /** A channel counts as dominant when it exceeds both others by this much (0..255). */
    static final int DOMINANCE = 60;
    /** Two renders count as equal when no channel differs by more than this. */
    static final int SAME = 2;

    private static OffscreenRenderer r;
    private Mesh square;
    private Camera camera;

    @BeforeAll
    static void open() {
        r = new OffscreenRenderer();
    }

    @AfterAll
    static void close() {
        if (r != null) r.close();
    }

    @BeforeEach
    void setUp() {
        // The square [-1, 1]² in z = 0, counter-clockwise seen from +z; UV (0, 0) at its bottom left.
        double[] p = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
        int[] t = {0, 1, 2, 0, 2, 3};
        double[] uv = {0, 0, 1, 0, 1, 1, 0, 1};
        square = Mesh.builder(p, t).texCoords(uv, null).build();
        camera = Camera.of(Camera.Preset.FRONT, new Bounds(-1, -1, 0, 1, 1, 0));
        SceneRenderer s = r.scene();
        s.setMesh(square);
        s.setTexture(quadrants());
        s.setMode(SceneRenderer.Mode.SHADED);
        s.setWireframeOverlay(false);
        s.clearTriangleScalars();
        s.setPoints(List.of(), 9, true);
        s.setPolylines(List.of());
    }

    /** 16×16: top left red, top right green, bottom left blue, bottom right white (row 0 is the top). */
    static InterleavedU8 quadrants() {
        InterleavedU8 img = Rgba.create(16, 16);
        for (int y = 0; y < 16; y++) {
            for (int x = 0; x < 16; x++) {
                int c = y < 8 ? (x < 8 ? 0xFFFF0000 : 0xFF00FF00) : (x < 8 ? 0xFF0000FF : 0xFFFFFFFF);
                Rgba.set(img, x, y, c);
            }
        }
        return img;
    }

    /** Window pixel of a model point. */
    private int[] pixel(double x, double y, double z) {
        Vector3f w = camera.project(x, y, z, SIZE, SIZE, new Vector3f());
        return new int[] {(int) Math.floor(w.x), (int) Math.floor(w.y)};
    }

    private static int at(InterleavedU8 img, int[] px) {
        return Rgba.get(img, px[0], px[1]);
    }

    /** 0 red, 1 green, 2 blue, or -1 when no channel dominates. */
    static int dominant(int argb) {
        int[] c = {(argb >> 16) & 255, (argb >> 8) & 255, argb & 255};
        for (int i = 0; i < 3; i++) {
            if (c[i] - c[(i + 1) % 3] > DOMINANCE && c[i] - c[(i + 2) % 3] > DOMINANCE) return i;
        }
        return -1;
    }

    static boolean same(InterleavedU8 a, InterleavedU8 b) {
        int[] pa = Rgba.toArgb(a), pb = Rgba.toArgb(b);
        for (int i = 0; i < pa.length; i++) {
            int x = pa[i], y = pb[i];
            for (int s = 0; s <= 16; s += 8) if (Math.abs(((x >> s) & 255) - ((y >> s) & 255)) > SAME) return false;
        }
        return true;
    }

    @Test
    void contextIsCoreProfile33OrLater() {
        String v = r.context().version();
        assertTrue(r.context().capabilities().OpenGL33, "GL 3.3: " + v);
        assertFalse(r.context().renderer().isBlank());
    }

    @Test
    void textureIsTheRightWayUpAndNotMirrored() {
        r.scene().setMode(SceneRenderer.Mode.TEXTURED);
        InterleavedU8 img = r.render(camera, SIZE, SIZE);
        assertEquals(0, dominant(at(img, pixel(-0.5, 0.5, 0))), "top left of the image is red");
        assertEquals(1, dominant(at(img, pixel(0.5, 0.5, 0))), "top right green");
        assertEquals(2, dominant(at(img, pixel(-0.5, -0.5, 0))), "bottom left blue");
        int white = at(img, pixel(0.5, -0.5, 0));
        assertEquals(-1, dominant(white), "bottom right white-ish");
        assertTrue((white & 255) > 100 && ((white >> 16) & 255) > 100, "bottom right is lit white, got " + Integer.toHexString(white));
    }

    @Test
    void backgroundGradientIsLighterAtTheTopAndTheSquareCoversTheCentre() {
        InterleavedU8 img = r.render(camera, SIZE, SIZE);
        assertEquals(SceneRenderer.DEFAULT_BACKGROUND_TOP & 0xFFFFFF, Rgba.get(img, 0, 0) & 0xFFFFFF, 1, "top row is the gradient's top colour");
        assertTrue(luma(Rgba.get(img, 0, SIZE - 1)) < luma(Rgba.get(img, 0, 0)), "darker at the bottom");
        int centre = Rgba.get(img, SIZE / 2, SIZE / 2);
        assertTrue(luma(centre) > luma(Rgba.get(img, 0, 0)), "the lit square is brighter than the background");
    }

    @Test
    void positionsAreReuploadedOnlyWhenTheirVersionChanges() {
        InterleavedU8 before = r.render(camera, SIZE, SIZE);
        double[] p = square.positions();
        for (int i = 0; i < p.length; i += 3) p[i] += 3;   // out of view to the right
        InterleavedU8 unmarked = r.render(camera, SIZE, SIZE);
        assertTrue(same(before, unmarked), "without markPositionsChanged the GL copy stays");
        square.markPositionsChanged();
        InterleavedU8 moved = r.render(camera, SIZE, SIZE);
        int centre = Rgba.get(moved, SIZE / 2, SIZE / 2);
        assertNotEquals(Rgba.get(before, SIZE / 2, SIZE / 2), centre, "after marking, the square has left the centre");
    }

    @Test
    void texCoordsAreReuploadedWhenTheirVersionChanges() {
        r.scene().setMode(SceneRenderer.Mode.TEXTURED);
        r.render(camera, SIZE, SIZE);
        double[] uv = square.texCoords();
        for (int i = 1; i < uv.length; i += 2) uv[i] = 1 - uv[i];   // flip v: red goes to the bottom left
        square.markTexCoordsChanged();
        InterleavedU8 img = r.render(camera, SIZE, SIZE);
        assertEquals(0, dominant(at(img, pixel(-0.5, -0.5, 0))), "flipped v puts red at the bottom left");
    }

    @Test
    void pointsOnTopShowThroughButDepthTestedOnesHideBehindTheSurface() {
        OverlayPoint behind = new OverlayPoint(0, 0, -0.5, 0x00FF00);
        r.scene().setPoints(List.of(behind), 11, false);
        InterleavedU8 hidden = r.render(camera, SIZE, SIZE);
        assertNotEquals(1, dominant(at(hidden, pixel(0, 0, -0.5))), "hidden behind the square");
        r.scene().setPoints(List.of(behind), 11, true);
        InterleavedU8 shown = r.render(camera, SIZE, SIZE);
        assertEquals(1, dominant(at(shown, pixel(0, 0, -0.5))), "on top");
        r.scene().setPoints(List.of(new OverlayPoint(0.4, 0.4, 0, 0x0000FF)), 11, false);
        InterleavedU8 onSurface = r.render(camera, SIZE, SIZE);
        assertEquals(2, dominant(at(onSurface, pixel(0.4, 0.4, 0))), "a depth-tested point lying on the surface wins by the offset");
    }

    @Test
    void labelsAreDrawnAsDigitsToTheUpperRightOfTheirPoint() {
        float diameter = 9;
        r.scene().setPoints(List.of(new OverlayPoint(0, 0, 0, 0x00FF00, 8)), diameter, true);
        InterleavedU8 img = r.render(camera, SIZE, SIZE);
        Vector3f w = camera.project(0, 0, 0, SIZE, SIZE, new Vector3f());
        int s = LabelPass.SCALE;
        // In continuous window coordinates the digit's 4×6-cell box starts diameter/2 + 1 pixels right of
        // the point and its top is diameter/2 + 1 + 3 cells above it. Glyph "8" has its whole top row lit
        // and the middle of its second row dark.
        double left = w.x + diameter / 2 + 1;
        double top = w.y - (diameter / 2 + 1 + 3 * s);
        int topRow = Rgba.get(img, (int) Math.floor(left + 1.5 * s), (int) Math.floor(top + 0.5 * s));
        int hole = Rgba.get(img, (int) Math.floor(left + 1.5 * s), (int) Math.floor(top + 1.5 * s));
        assertTrue(luma(topRow) > 200, "top bar of the 8 is white, got " + Integer.toHexString(topRow));
        assertTrue(luma(hole) < 60, "inside the upper loop of the 8 is the dark box, got " + Integer.toHexString(hole));
    }

    @Test
    void polylineIsDrawnWithItsWidthInPixels() {
        float width = 7;
        r.scene().setPolylines(List.of(new Polyline(new double[] {-0.8, 0, 0, 0.8, 0, 0}, 0xFF0000, width, false, false)));
        InterleavedU8 img = r.render(camera, SIZE, SIZE);
        int[] c = pixel(0, 0, 0);
        assertEquals(0, dominant(Rgba.get(img, c[0], c[1])), "on the line");
        assertEquals(0, dominant(Rgba.get(img, c[0], c[1] + (int) (width / 2) - 1)), "inside the width");
        assertNotEquals(0, dominant(Rgba.get(img, c[0], c[1] + (int) width)), "beyond the width");
    }

    @Test
    void triangleScalarsColourEachTriangleThroughTheMap() {
        ColorMap redGreen = t -> t < 0.5 ? 0xFF0000 : 0x00FF00;
        r.scene().setTriangleScalars(new float[] {0f, 1f}, 0f, 1f, redGreen);
        InterleavedU8 img = r.render(camera, SIZE, SIZE);
        // Triangle 0 (0, 1, 2) is below the diagonal from (-1,-1) to (1,1), triangle 1 above it.
        assertEquals(0, dominant(at(img, pixel(0.5, -0.5, 0))), "triangle 0: value 0 → red");
        assertEquals(1, dominant(at(img, pixel(-0.5, 0.5, 0))), "triangle 1: value 1 → green");
        r.scene().setTriangleScalars(new float[] {Float.NaN, 1f}, 0f, 1f, redGreen);
        img = r.render(camera, SIZE, SIZE);
        assertEquals(-1, dominant(at(img, pixel(0.5, -0.5, 0))), "NaN keeps the surface colour");
        assertThrows(IllegalArgumentException.class, () -> r.scene().setTriangleScalars(new float[3], 0, 1, null));
    }

    @Test
    void wireframeDrawsEdgesNotInteriors() {
        r.scene().setMode(SceneRenderer.Mode.WIREFRAME);
        InterleavedU8 wire = r.render(camera, SIZE, SIZE);
        r.scene().setMode(SceneRenderer.Mode.SHADED);
        r.scene().setSurfaceColor(0x000000);
        InterleavedU8 black = r.render(camera, SIZE, SIZE);
        r.scene().setSurfaceColor(SceneRenderer.DEFAULT_SURFACE);
        // Inside a triangle, away from edges, the wireframe shows the background; the shaded black surface covers it.
        int[] inside = pixel(0.5, -0.2, 0);
        assertEquals(luma(backgroundAt(inside[1])), luma(Rgba.get(wire, inside[0], inside[1])), 3, "interior shows the background");
        assertTrue(luma(Rgba.get(black, inside[0], inside[1])) < 30, "the same pixel is covered by the surface when shaded");
        // The diagonal edge passes within a pixel of the centre: some pixel of the 3×3 around it has the light wire colour.
        int[] c = pixel(0, 0, 0);
        int brightest = 0;
        for (int dy = -1; dy <= 1; dy++) for (int dx = -1; dx <= 1; dx++) brightest = Math.max(brightest, luma(Rgba.get(wire, c[0] + dx, c[1] + dy)));
        assertTrue(brightest > 150, "the diagonal edge is drawn in the light wire colour, brightest " + brightest);
    }

    private static int backgroundAt(int row) {
        double t = 1 - (row + 0.5) / SIZE;
        return ColorMap.lerp(SceneRenderer.DEFAULT_BACKGROUND_BOTTOM, SceneRenderer.DEFAULT_BACKGROUND_TOP, t);
    }

    static int luma(int argb) {
        return (((argb >> 16) & 255) * 3 + ((argb >> 8) & 255) * 6 + (argb & 255)) / 10;
    }
}
