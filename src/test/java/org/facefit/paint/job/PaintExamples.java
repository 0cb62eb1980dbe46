package org.facefit.paint.job;

import boofcv.struct.image.InterleavedU8;
import java.util.Random;
import org.facefit.image.Downsample;
import org.facefit.image.Draw;
import org.facefit.image.Rgba;

/** Small generated examples for the painting tests: the embedded portrait shrunk onto a seeded noise canvas. */
public final class PaintExamples {
    /** Side of the generated photo. */
    public static final int SIDE = 320;

    private PaintExamples() {
    }

    /** The embedded portrait at 200 px on a {@value #SIDE} px canvas of seeded grey-green noise, off-centre. */
    public static InterleavedU8 photo(long seed) {
        Random r = new Random(seed);
        InterleavedU8 img = Rgba.create(SIDE, SIDE);
        for (int y = 0; y < SIDE; y++) {
            for (int x = 0; x < SIDE; x++) Rgba.setRgb(img, x, y, 90 + r.nextInt(40), 110 + r.nextInt(40), 90 + r.nextInt(40));
        }
        InterleavedU8 face = Downsample.toFit(PaintExample.embedded().photo(), 256);
        InterleavedU8 small = Rgba.create(200, 200);
        for (int y = 0; y < 200; y++) {
            for (int x = 0; x < 200; x++) small.data[small.getIndex(x, y)] = 0;
        }
        double f = face.width / 200.0;
        for (int y = 0; y < 200; y++) {
            for (int x = 0; x < 200; x++) Rgba.set(small, x, y, Rgba.get(face, (int) (x * f), (int) (y * f)) | 0xFF000000);
        }
        Draw.paste(img, small, 40 + r.nextInt(40), 30 + r.nextInt(40));
        return img;
    }

    /** A photo with no face: seeded noise and a few bars. */
    public static InterleavedU8 noFace(long seed) {
        Random r = new Random(seed);
        InterleavedU8 img = Rgba.create(SIDE, SIDE);
        for (int y = 0; y < SIDE; y++) {
            for (int x = 0; x < SIDE; x++) {
                int v = 60 + r.nextInt(60) + ((x / 40) % 2) * 80;
                Rgba.setRgb(img, x, y, v, v, v);
            }
        }
        return img;
    }

    /** Small sizes that keep a test run short. */
    public static PaintSettings small(long seed) {
        return new PaintSettings(128, 96, PaintSettings.defaults().analogy()).withSeed(seed);
    }
}
