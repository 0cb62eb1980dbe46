package org.facefit.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The independent background check on the synthetic portrait of {@link HeadSegmentationTest} (its truth known)
 * and its variants: the background around the head is found, the hair and the face are not — also when the
 * photo's frame cuts the hair ("cut": the hair reaches above the top edge).
 */
class BackgroundCheckTest {
    /** At least this fraction of the background above the chin is called background. */
    static final double MIN_BACKGROUND_FOUND = 0.9;
    /** At most this fraction of the hair is called background. */
    static final double MAX_HAIR_CALLED = 0.05;

    @ParameterizedTest
    @ValueSource(strings = {"plain", "mirror", "half", "recolour", "moved", "cut"})
    void findsTheBackgroundNotTheHair(String variant) {
        HeadSegmentationTest.Portrait p = switch (variant) {
            case "mirror" -> HeadSegmentationTest.portrait(1, 0, 0, true, false);
            case "half" -> HeadSegmentationTest.portrait(0.5, 0, 0, false, false);
            case "recolour" -> HeadSegmentationTest.portrait(1, 0, 0, false, true);
            case "moved" -> HeadSegmentationTest.portrait(1, 70, 20, false, false);
            // the frame cuts the hair: the top edge shows hair above the face, wall beside it
            case "cut" -> HeadSegmentationTest.portrait(1, 0, -130, false, false);
            default -> HeadSegmentationTest.portrait(1, 0, 0, false, false);
        };
        boolean[] bg = BackgroundCheck.classify(p.argb(), p.w(), p.h(), p.face());
        int background = 0, found = 0, hair = 0, hairCalled = 0, faceCalled = 0;
        for (int i = 0; i < bg.length; i++) {
            int t = p.truth()[i];
            if (t == HeadSegmentationTest.BACKGROUND && i / p.w() < p.cy() + p.b()) {
                background++;
                if (bg[i]) found++;
            }
            if (t == HeadSegmentationTest.HAIR) {
                hair++;
                if (bg[i]) hairCalled++;
            }
            if (t == HeadSegmentationTest.FACE && bg[i]) faceCalled++;
        }
        double f = found / (double) background, hc = hairCalled / (double) hair;
        System.out.printf("check %s: background found %.4f, hair called background %.4f%n", variant, f, hc);
        assertTrue(f >= MIN_BACKGROUND_FOUND, variant + ": background found " + f);
        assertTrue(hc <= MAX_HAIR_CALLED, variant + ": hair called background " + hc);
        assertEquals(0, faceCalled, "the face is never background");
    }
}
