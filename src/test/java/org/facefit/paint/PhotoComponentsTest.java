package org.facefit.paint;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import org.facefit.data.EmbeddedData;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * {@link PhotoComponents} on the embedded portrait's landmarks and on variants of them: mirrored (left and right
 * swap), turned a quarter (the same counts), halved (the counts scale by about a quarter).
 */
class PhotoComponentsTest {
    static final int W = 512, H = 512;
    /** Share by which a component's pixel count may differ between a variant and the original (rasterisation). */
    static final double COUNT_TOLERANCE = 0.05;
    /**
     * The same at half size: the pads and the inset are whole pixels, rounded at each size, and a small component
     * (an eye: ~550 px, ~140 at half size) changes by a larger share (measured up to 19 %).
     */
    static final double HALVED_TOLERANCE = 0.25;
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
    void everyComponentIsThereAndLeftIsOnTheImagesRight() {
        ComponentMasks m = PhotoComponents.of(xy, W, H, 0);
        for (FaceComponent c : FaceComponent.values()) assertTrue(m.count(c) > 100, c + ": " + m.count(c));
        assertTrue(centreX(m, FaceComponent.LEFT_EYE) > centreX(m, FaceComponent.RIGHT_EYE));
        assertTrue(centreX(m, FaceComponent.LEFT_CHEEK) > centreX(m, FaceComponent.RIGHT_CHEEK));
        assertTrue(centreY(m, FaceComponent.FOREHEAD) < centreY(m, FaceComponent.NOSE));
        assertTrue(centreY(m, FaceComponent.CHIN) > centreY(m, FaceComponent.MOUTH));
    }

    @Test
    void aMirroredPhotoSwapsLeftAndRight() {
        double[] mirrored = xy.clone();
        for (int i = 0; i < mirrored.length; i += 2) mirrored[i] = W - mirrored[i];
        ComponentMasks a = PhotoComponents.of(xy, W, H, 0), b = PhotoComponents.of(mirrored, W, H, 0);
        assertClose(a.count(FaceComponent.LEFT_EYE), b.count(FaceComponent.RIGHT_EYE));
        assertClose(a.count(FaceComponent.LEFT_CHEEK), b.count(FaceComponent.RIGHT_CHEEK));
        assertClose(a.count(FaceComponent.FOREHEAD), b.count(FaceComponent.FOREHEAD));
        assertTrue(centreX(b, FaceComponent.LEFT_EYE) < centreX(b, FaceComponent.RIGHT_EYE));
    }

    @Test
    void aTurnedOrHalvedPhotoKeepsItsComponents() {
        double[] turned = new double[xy.length], half = new double[xy.length];
        for (int i = 0; i < xy.length; i += 2) {
            turned[i] = H - xy[i + 1];
            turned[i + 1] = xy[i];
            half[i] = xy[i] / 2;
            half[i + 1] = xy[i + 1] / 2;
        }
        ComponentMasks a = PhotoComponents.of(xy, W, H, 0);
        ComponentMasks t = PhotoComponents.of(turned, H, W, 0);
        ComponentMasks h = PhotoComponents.of(half, W / 2, H / 2, 0);
        for (FaceComponent c : FaceComponent.values()) {
            assertEquals(a.count(c), t.count(c), COUNT_TOLERANCE * a.count(c), c + " turned");
            assertEquals(a.count(c) / 4.0, h.count(c), HALVED_TOLERANCE * a.count(c) / 4.0, c + " halved");
        }
    }

    static void assertClose(double expected, double actual) {
        assertEquals(expected, actual, COUNT_TOLERANCE * expected);
    }

    static double centreX(ComponentMasks m, FaceComponent c) {
        double s = 0;
        int n = 0;
        for (int y = 0; y < m.height(); y++) {
            for (int x = 0; x < m.width(); x++) {
                if (m.label(x, y) == c.ordinal()) {
                    s += x;
                    n++;
                }
            }
        }
        return s / n;
    }

    static double centreY(ComponentMasks m, FaceComponent c) {
        double s = 0;
        int n = 0;
        for (int y = 0; y < m.height(); y++) {
            for (int x = 0; x < m.width(); x++) {
                if (m.label(x, y) == c.ordinal()) {
                    s += y;
                    n++;
                }
            }
        }
        return s / n;
    }
}
