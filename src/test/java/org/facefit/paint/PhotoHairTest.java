package org.facefit.paint;

import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.io.InputStream;
import java.util.Random;
import org.facefit.data.EmbeddedData;
import org.facefit.image.Rgba;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The photo's components with its colours ({@link PhotoComponents}, {@link PhotoHair}) on a drawn portrait laid over
 * the embedded portrait's landmarks: skin inside the outline, dark brows, white hair from above the outline's top
 * down over the top of the forehead, a specular spot on the nose (the skin mixed with 45 % white: dimmer than the
 * lit cheek), a gold and a blue curtain behind; the person
 * segmentation given is the outline alone (one that misses light hair). Checked on the drawing, mirrored, at 0.6 and
 * 1.5 times the size and with every colour's hue turned.
 */
class PhotoHairTest {
    static final int SIZE = 512;
    /** Share of the drawn hair above the brows that the forehead must take as its source. */
    static final double HAIR_IN_FOREHEAD = 0.9;
    /** Share of the drawn background (curtain) that the forehead may take. */
    static final double BACKGROUND_IN_FOREHEAD = 0.01;
    /** Share of the drawn brows that must stay in the brow components. */
    static final double BROW_KEPT = 0.95;
    /** Share of the nose's skin (the spot aside) that must stay in the nose. */
    static final double NOSE_KEPT = 0.9;
    static double[] xy;

    @BeforeAll
    static void load() throws IOException {
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_LANDMARKS)) {
            double[] xyz = LandmarkFile.read(in, "astronaut landmarks");
            xy = new double[2 * (xyz.length / 3)];
            for (int i = 0; i < xyz.length / 3; i++) {
                xy[2 * i] = xyz[3 * i];
                xy[2 * i + 1] = xyz[3 * i + 1];
            }
        }
    }

    @Test
    void theDrawing() {
        check(xy, SIZE, 0);
    }

    @Test
    void mirrored() {
        double[] m = xy.clone();
        for (int i = 0; i < m.length; i += 2) m[i] = SIZE - m[i];
        check(m, SIZE, 0);
    }

    @Test
    void rescaled() {
        for (double s : new double[] {0.6, 1.5}) {
            double[] m = xy.clone();
            for (int i = 0; i < m.length; i++) m[i] *= s;
            check(m, (int) Math.round(SIZE * s), 0);
        }
    }

    @Test
    void hueTurned() {
        check(xy, SIZE, 0.35);
    }

    /** Draws the portrait over the landmarks {@code p} and checks the forehead, brows and nose sources. */
    static void check(double[] p, int size, double hueTurn) {
        Drawing d = draw(p, size, hueTurn);
        ComponentMasks m = PhotoComponents.of(p, size, size, 2, d.image, d.outline);
        int fore = FaceComponent.FOREHEAD.ordinal();
        int hair = 0, hairIn = 0, bg = 0, bgIn = 0, brow = 0, browIn = 0, spotIn = 0, nose = 0, noseIn = 0;
        var noseWide = m.widened(FaceComponent.NOSE);
        for (int i = 0; i < size * size; i++) {
            int l = m.label(i % size, i / size);
            if (d.kind[i] == HAIR && d.aboveBrows[i]) {
                hair++;
                if (l == fore) hairIn++;
            }
            if (d.kind[i] == BACKGROUND) {
                bg++;
                if (l == fore) bgIn++;
            }
            if (d.kind[i] == BROW) {
                brow++;
                if (l == FaceComponent.LEFT_EYEBROW.ordinal() || l == FaceComponent.RIGHT_EYEBROW.ordinal()) browIn++;
            }
            for (FaceComponent c : PhotoComponents.HIGHLIGHT_CHECKED) {
                if (d.kind[i] == SPOT && m.widened(c).data[i] != 0) spotIn++;
            }
            if (d.kind[i] == SKIN && d.nose[i]) {
                nose++;
                if (noseWide.data[i] != 0) noseIn++;
            }
        }
        String what = size + " px, hue " + hueTurn + ": ";
        assertTrue(hairIn >= HAIR_IN_FOREHEAD * hair, what + "hair in the forehead " + hairIn + " of " + hair);
        assertTrue(bgIn <= BACKGROUND_IN_FOREHEAD * bg, what + "background in the forehead " + bgIn + " of " + bg);
        assertTrue(browIn >= BROW_KEPT * brow, what + "brow pixels kept " + browIn + " of " + brow);
        assertTrue(spotIn == 0, what + "highlight pixels in a skin or brow source " + spotIn);
        assertTrue(noseIn >= NOSE_KEPT * nose, what + "nose skin kept " + noseIn + " of " + nose);
    }

    static final byte BACKGROUND = 0, SKIN = 1, HAIR = 2, BROW = 3, SPOT = 4;

    record Drawing(InterleavedU8 image, byte[] kind, boolean[] outline, boolean[] aboveBrows, boolean[] nose) {
    }

    static Drawing draw(double[] p, int size, double hueTurn) {
        FaceFrame f = FaceFrame.of(p);
        MediaPipeRegions mp = MediaPipeRegions.embedded();
        double d = f.eyeDistance();
        boolean[] outline = PhotoComponents.polygon(p, mp.get("silhouette"), size, size);
        boolean[] brows = PhotoComponents.polygon(p, mp.ring("rightEyebrowUpper", "rightEyebrowLower"), size, size);
        boolean[] left = PhotoComponents.polygon(p, mp.ring("leftEyebrowUpper", "leftEyebrowLower"), size, size);
        double top = Double.POSITIVE_INFINITY, side = 0, browV = Double.POSITIVE_INFINITY;
        for (int i : mp.get("silhouette")) {
            top = Math.min(top, f.v(p[2 * i], p[2 * i + 1]));
            side = Math.max(side, Math.abs(f.u(p[2 * i], p[2 * i + 1])));
        }
        for (int i : mp.get("rightEyebrowUpper")) browV = Math.min(browV, f.v(p[2 * i], p[2 * i + 1]));
        for (int i : mp.get("leftEyebrowUpper")) browV = Math.min(browV, f.v(p[2 * i], p[2 * i + 1]));
        double[] tip = {p[2 * 4], p[2 * 4 + 1]};
        Random rnd = new Random(5);
        InterleavedU8 img = Rgba.create(size, size);
        byte[] kind = new byte[size * size];
        boolean[] above = new boolean[size * size], nose = new boolean[size * size];
        for (int y = 0; y < size; y++) {
            for (int x = 0; x < size; x++) {
                int i = y * size + x;
                double px = x + 0.5, py = y + 0.5, u = f.u(px, py), v = f.v(px, py);
                double hu = u / (0.95 * side), hv = (v - top) / (0.45 * d);
                boolean inHair = v < top + 0.3 * d && hu * hu + hv * hv <= 1.0 || (outline[i] && v < top + 0.3 * d);
                double spot = Math.hypot(px - tip[0], py - tip[1]);
                byte k;
                if (spot < 0.06 * d && outline[i]) k = SPOT;
                else if (brows[i] || left[i]) k = BROW;
                else if (inHair && v < browV - 0.15 * d) k = HAIR;
                else if (outline[i]) k = SKIN;
                else k = BACKGROUND;
                kind[i] = k;
                above[i] = v < browV - 0.15 * d;
                nose[i] = Math.hypot(px - tip[0], py - tip[1]) < 0.25 * d && spot >= 0.12 * d;
                double n = rnd.nextGaussian();
                double[] c = switch (k) {
                    case SKIN -> skin(n, u, v, d);
                    case HAIR -> {
                        double g = 215 + 18 * n;
                        yield new double[] {g, g, g - 4};
                    }
                    case BROW -> new double[] {90 + 6 * n, 65 + 5 * n, 50 + 4 * n};
                    case SPOT -> {
                        double[] k0 = skin(n, u, v, d);
                        yield new double[] {0.55 * k0[0] + 0.45 * 255, 0.55 * k0[1] + 0.45 * 255, 0.55 * k0[2] + 0.45 * 255};
                    }
                    default -> x < size / 2 ? new double[] {205 + 8 * n, 165 + 6 * n, 60 + 5 * n}
                            : new double[] {45 + 5 * n, 75 + 6 * n, 160 + 8 * n};
                };
                c = turnHue(c, hueTurn);
                Rgba.setRgb(img, x, y, clamp(c[0]), clamp(c[1]), clamp(c[2]));
            }
        }
        return new Drawing(img, kind, outline, above, nose);
    }

    /** Skin lit from one side: ±30 grey levels across the face, as on a real portrait, plus noise. */
    static double[] skin(double n, double u, double v, double d) {
        double shade = 30 * Math.max(-1, Math.min(1, u / d)) - 8 * v / d;
        double k = 1 + shade / 170;
        return new double[] {(200 + 8 * n) * k, (145 + 6 * n) * k, (118 + 5 * n) * k};
    }

    /** Rotates the colour about the grey axis by {@code turn} of a full turn (Rodrigues' formula). */
    static double[] turnHue(double[] c, double turn) {
        double a = 2 * Math.PI * turn, k = 1 / Math.sqrt(3), cos = Math.cos(a), sin = Math.sin(a);
        double dot = k * (c[0] + c[1] + c[2]);
        double[] axis = {k, k, k}, out = new double[3];
        double[] cross = {axis[1] * c[2] - axis[2] * c[1], axis[2] * c[0] - axis[0] * c[2], axis[0] * c[1] - axis[1] * c[0]};
        for (int j = 0; j < 3; j++) out[j] = c[j] * cos + cross[j] * sin + axis[j] * dot * (1 - cos);
        return out;
    }

    static int clamp(double v) {
        return (int) Math.max(0, Math.min(255, Math.round(v)));
    }
}
