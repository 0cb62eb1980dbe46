package org.facefit.landmarks;

import static org.junit.jupiter.api.Assertions.assertEquals;

import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;
import org.junit.jupiter.api.Test;

/** The crop tensor against the photo's own bilinear sampler ({@code Rgba.sample}), rotated, mirrored, past the border. */
class CropWindowTest {
    /** Float rounding of values in [−1, 1]. */
    static final double TOL = 1e-5;

    @Test
    void sameSamplesAsTheImageSampler() throws Exception {
        InterleavedU8 photo = Portraits.astronaut();
        int n = 48;
        for (CropWindow w : new CropWindow[] {new CropWindow(250, 240, 300, 0.4), new CropWindow(40, 500, 200, -2.0)}) {
            for (boolean black : new boolean[] {false, true}) {
                for (boolean mirror : new boolean[] {false, true}) {
                    float[] t = w.tensor(photo, n, -1f, 1f, black, mirror);
                    double[] rgba = new double[4];
                    for (int j = 0; j < n; j++) {
                        for (int i = 0; i < n; i++) {
                            double u = ((mirror ? n - i - 0.5 : i + 0.5)) / n, v = (j + 0.5) / n;
                            double x = w.photoX(u, v), y = w.photoY(u, v);
                            boolean out = x < 0 || y < 0 || x > photo.width || y > photo.height;
                            Rgba.sample(photo, x - 0.5, y - 0.5, rgba);
                            for (int c = 0; c < 3; c++) {
                                double want = black && out ? -1 : -1 + 2 * rgba[c] / 255;
                                assertEquals(want, t[3 * (j * n + i) + c], TOL, "pixel " + i + ", " + j + " channel " + c);
                            }
                        }
                    }
                }
            }
        }
    }
}
