package org.facefit.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.facefit.image.Rgba;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.Test;

/** The fill on a synthetic mapping: a flat grid facing the camera, its upper half the "face". */
class RestOfHeadFillTest {
    /** Largest per-channel difference of a filled pixel from the skin's mean colour (noise is ±{@value #NOISE}). */
    static final int TOL_FILL_RGB = 10;
    /** Per-channel noise amplitude of the synthetic skin. */
    static final int NOISE = 6;
    static final int SIZE = 64, GRID = 17;
    static final int[] SKIN = {200, 150, 120};

    /** Grid vertices (x, y, 0) with UV (x, y) on the unit square; triangles turn counter-clockwise seen from +z. */
    static Mesh grid() {
        double[] p = new double[3 * GRID * GRID];
        for (int j = 0; j < GRID; j++) for (int i = 0; i < GRID; i++) {
            int v = j * GRID + i;
            p[3 * v] = i / (GRID - 1.0);
            p[3 * v + 1] = j / (GRID - 1.0);
        }
        int[] t = new int[6 * (GRID - 1) * (GRID - 1)];
        int w = 0;
        for (int j = 0; j + 1 < GRID; j++) for (int i = 0; i + 1 < GRID; i++) {
            int a = j * GRID + i, b = a + 1, c = a + GRID + 1, d = a + GRID;
            t[w++] = a; t[w++] = b; t[w++] = c;
            t[w++] = a; t[w++] = c; t[w++] = d;
        }
        return Mesh.of(p, t);
    }

    static double[] uvOf(Mesh m) {
        double[] uv = new double[2 * m.vertexCount()];
        for (int v = 0; v < m.vertexCount(); v++) { uv[2 * v] = m.x(v); uv[2 * v + 1] = m.y(v); }
        return uv;
    }

    /** Triangles whose centroid lies above y = 0.5: the "face". */
    static int[] upperHalf(Mesh m) {
        List<Integer> out = new ArrayList<>();
        int[] t = m.triangles();
        for (int f = 0; f < m.triangleCount(); f++) {
            double y = (m.y(t[3 * f]) + m.y(t[3 * f + 1]) + m.y(t[3 * f + 2])) / 3;
            if (y > 0.5) out.add(f);
        }
        return out.stream().mapToInt(Integer::intValue).toArray();
    }

    /** Skin with noise everywhere, a white block in the lower half (rows 40–55, columns 20–43). */
    static InterleavedU8 photo() {
        Random r = new Random(7);
        InterleavedU8 img = Rgba.create(SIZE, SIZE);
        for (int y = 0; y < SIZE; y++) for (int x = 0; x < SIZE; x++) {
            if (y >= 40 && y <= 55 && x >= 20 && x <= 43) Rgba.setRgb(img, x, y, 255, 255, 255);
            else Rgba.setRgb(img, x, y, SKIN[0] + r.nextInt(2 * NOISE + 1) - NOISE, SKIN[1] + r.nextInt(2 * NOISE + 1) - NOISE, SKIN[2] + r.nextInt(2 * NOISE + 1) - NOISE);
        }
        return img;
    }

    @Test
    void whiteBlockUsedOnlyByTheRestIsFilledWithSkinAndTheFaceIsUnchanged() {
        Mesh m = grid();
        InterleavedU8 photo = photo();
        InterleavedU8 before = photo.clone();
        RestOfHeadFill.Result r = RestOfHeadFill.prepare(photo, m, uvOf(m), upperHalf(m), 0.5, RestOfHeadFill.Config.DEFAULT);
        assertTrue(java.util.Arrays.equals(Rgba.toArgb(before), Rgba.toArgb(photo)), "the photo itself is not changed");
        assertEquals(16 * 24, r.filled(), "exactly the white block is unusable (all of it lies below the cut, facing the camera)");
        for (int y = 0; y < SIZE; y++) for (int x = 0; x < SIZE; x++) {
            int got = Rgba.get(r.texture(), x, y), was = Rgba.get(photo, x, y);
            boolean block = y >= 40 && y <= 55 && x >= 20 && x <= 43;
            if (block) {
                for (int c = 0; c < 3; c++) {
                    int ch = (got >>> (16 - 8 * c)) & 0xFF;
                    assertTrue(Math.abs(ch - SKIN[c]) <= TOL_FILL_RGB, "pixel " + x + "," + y + " channel " + c + ": " + ch + " vs skin " + SKIN[c]);
                }
                assertEquals(0xFF, got >>> 24, "filled pixels are opaque");
            } else {
                assertEquals(was, got, "pixel " + x + "," + y + " outside the block is the photo's");
            }
            assertEquals(block, r.filledMask()[y * SIZE + x]);
        }
    }

    @Test
    void aBlockInTheFaceIsNeverTouched() {
        Mesh m = grid();
        InterleavedU8 photo = photo();
        // the same white block, now in the face half (rows 8–23)
        for (int y = 8; y <= 23; y++) for (int x = 20; x <= 43; x++) Rgba.setRgb(photo, x, y, 255, 255, 255);
        RestOfHeadFill.Result r = RestOfHeadFill.prepare(photo, m, uvOf(m), upperHalf(m), 0.5, RestOfHeadFill.Config.DEFAULT);
        for (int y = 0; y < SIZE / 2; y++) for (int x = 0; x < SIZE; x++) assertEquals(Rgba.get(photo, x, y), Rgba.get(r.texture(), x, y), "face pixel " + x + "," + y);
    }

    @Test
    void aboveTheCutOnlyBackgroundIsReplaced() {
        Mesh m = grid();
        InterleavedU8 photo = photo();
        // lower half: a warm brown "hair" band (rows 34–37) and a grey "wall" block (rows 44–51), all above a cut at y = −1
        for (int y = 34; y <= 37; y++) for (int x = 0; x < SIZE; x++) Rgba.setRgb(photo, x, y, 110, 85, 55);
        for (int y = 44; y <= 51; y++) for (int x = 10; x <= 30; x++) Rgba.setRgb(photo, x, y, 205, 200, 198);
        for (int y = 40; y <= 55; y++) for (int x = 20; x <= 43; x++) if (!(y >= 44 && y <= 51 && x <= 30)) Rgba.setRgb(photo, x, y, SKIN[0], SKIN[1], SKIN[2]);
        RestOfHeadFill.Result r = RestOfHeadFill.prepare(photo, m, uvOf(m), upperHalf(m), -1, RestOfHeadFill.Config.RULE_ONLY);
        for (int x = 0; x < SIZE; x++) for (int y = 34; y <= 37; y++) assertEquals(Rgba.get(photo, x, y), Rgba.get(r.texture(), x, y), "hair " + x + "," + y + " stays");
        assertEquals(8 * 21, r.filled(), "the grey block is background");
    }

    @Test
    void noFaceMeansNoChange() {
        Mesh m = grid();
        InterleavedU8 photo = photo();
        RestOfHeadFill.Result r = RestOfHeadFill.prepare(photo, m, uvOf(m), new int[0], 0.5, RestOfHeadFill.Config.DEFAULT);
        assertEquals(0, r.filled());
        assertTrue(java.util.Arrays.equals(Rgba.toArgb(photo), Rgba.toArgb(r.texture())));
    }
}
