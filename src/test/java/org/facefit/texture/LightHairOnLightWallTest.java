package org.facefit.texture;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * Hair of the wall's own colour: a synthetic portrait whose hair is strands (rows of the wall's colour lighter and
 * darker by {@link #STRAND_CONTRAST}, two pixels each, so that any box average of them is the wall's colour) in front
 * of a smooth wall, a skin face below it. Colour alone cannot tell the two apart; the fine-scale texture can. The
 * independent check ({@link BackgroundCheck}) must find the wall and not the hair, and the segmentation
 * ({@link HeadSegmentation}) must keep the hair; on the portrait, mirrored, at half and 1.5× size.
 */
class LightHairOnLightWallTest {
    static final int STRAND_CONTRAST = 24;
    /** At most this fraction of the hair may be called background. */
    static final double MAX_HAIR_CALLED = 0.05;
    /** At least this fraction of the wall within the head's reach (2.2 face radii) must be called background. */
    static final double MIN_WALL_FOUND = 0.9;
    static final int[] WALL = {226, 222, 214}, SKIN = {205, 150, 125};
    static final int FACE = 1, HAIR = 2, WALL_T = 3;

    @ParameterizedTest
    @ValueSource(doubles = {1.0, -1.0, 0.5, 1.5})
    void hairIsNotTheWall(double scale) {
        boolean mirror = scale < 0;
        double s = Math.abs(scale);
        int w = (int) Math.round(400 * s), h = (int) Math.round(500 * s);
        double cx = (mirror ? 180 : 220) * s, cy = 280 * s, a = 60 * s, b = 80 * s;
        int[] argb = new int[w * h], truth = new int[w * h];
        boolean[] face = new boolean[w * h];
        Random r = new Random(5);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                double fx = (x + 0.5 - cx) / a, fy = (y + 0.5 - cy) / b;
                double hx = (x + 0.5 - cx) / (1.3 * a), hy = (y + 0.5 - (cy - 0.3 * b)) / (1.45 * b);
                int i = y * w + x, d;
                int[] c;
                if (fx * fx + fy * fy <= 1) { c = SKIN; truth[i] = FACE; face[i] = true; d = 0; }
                else if (hx * hx + hy * hy <= 1 && y < cy) {
                    c = WALL;
                    truth[i] = HAIR;
                    d = (y / 2) % 2 == 0 ? STRAND_CONTRAST : -STRAND_CONTRAST;
                }
                else { c = WALL; truth[i] = WALL_T; d = 0; }
                int n = r.nextInt(5) - 2;
                argb[i] = 0xFF000000 | ch(c[0] + d + n) << 16 | ch(c[1] + d + n) << 8 | ch(c[2] + d + n);
            }
        }
        boolean[] check = BackgroundCheck.classify(argb, w, h, face);
        boolean[] seg = HeadSegmentation.segment(argb, w, h, face).background();
        int hair = 0, checkHair = 0, segHair = 0, wall = 0, checkWall = 0, segWall = 0;
        for (int i = 0; i < argb.length; i++) {
            double x = i % w + 0.5, y = i / w + 0.5;
            if (truth[i] == HAIR) {
                hair++;
                if (check[i]) checkHair++;
                if (seg[i]) segHair++;
            } else if (truth[i] == WALL_T && Math.abs(x - cx) < 2.2 * a && y < cy + b && y > cy - 2.4 * b) {
                wall++;
                if (check[i]) checkWall++;
                if (seg[i]) segWall++;
            }
        }
        double ch = checkHair / (double) hair, sh = segHair / (double) hair;
        double cw = checkWall / (double) wall, sw = segWall / (double) wall;
        System.out.printf("light hair x%.1f%s: check hair %.4f wall %.4f, segmentation hair %.4f wall %.4f%n", s,
                mirror ? " mirrored" : "", ch, cw, sh, sw);
        assertTrue(ch <= MAX_HAIR_CALLED, "the check calls " + ch + " of the hair background");
        assertTrue(cw >= MIN_WALL_FOUND, "the check finds " + cw + " of the wall");
        assertTrue(sh <= MAX_HAIR_CALLED, "the segmentation calls " + sh + " of the hair background");
        assertTrue(sw >= MIN_WALL_FOUND, "the segmentation calls " + sw + " of the wall background");
    }

    static int ch(int v) {
        return Math.max(0, Math.min(255, v));
    }
}
