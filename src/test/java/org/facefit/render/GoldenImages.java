package org.facefit.render;

import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;

/**
 * Compares rendered images with the PNGs committed in {@code src/test/resources/golden/}. Run with
 * {@code -Dfacefit.updateGolden=true} to (re)write them — then look at them before committing.
 * On a mismatch the actual image and a diff image go to {@code target/golden-failures/}.
 */
final class GoldenImages {
    /** A channel may differ by this much (0..255) before the pixel counts as different: rasterisation and filtering noise. */
    static final int PIXEL_TOLERANCE = 24;
    /** At most this fraction of the pixels may differ (edge pixels move with sub-pixel changes). */
    static final double MAX_DIFFERING_FRACTION = 0.01;
    static final String UPDATE_PROPERTY = "facefit.updateGolden";
    static final Path SOURCE_DIR = Path.of("src", "test", "resources", "golden");
    static final Path FAILURE_DIR = Path.of("target", "golden-failures");

    private GoldenImages() {
    }

    static void assertMatches(String name, InterleavedU8 actual) throws IOException {
        if (Boolean.getBoolean(UPDATE_PROPERTY)) {
            Files.createDirectories(SOURCE_DIR);
            ImageFiles.writePng(actual, SOURCE_DIR.resolve(name + ".png"));
            return;
        }
        InterleavedU8 golden;
        try (InputStream in = GoldenImages.class.getResourceAsStream("/golden/" + name + ".png")) {
            if (in == null) {
                Path out = writeFailure(name + "-actual.png", actual);
                fail("no golden image golden/" + name + ".png; actual written to " + out.toAbsolutePath()
                        + " (generate with -D" + UPDATE_PROPERTY + "=true)");
                return;
            }
            golden = ImageFiles.read(in, "golden/" + name + ".png");
        }
        if (golden.width != actual.width || golden.height != actual.height) {
            Path out = writeFailure(name + "-actual.png", actual);
            fail("golden " + name + " is " + golden.width + "×" + golden.height + ", actual " + actual.width + "×"
                    + actual.height + "; actual written to " + out.toAbsolutePath());
        }
        int n = actual.width * actual.height;
        int[] a = Rgba.toArgb(actual), g = Rgba.toArgb(golden);
        int[] diff = new int[n];
        int differing = 0;
        int worst = 0;
        for (int i = 0; i < n; i++) {
            int d = Math.max(Math.abs(((a[i] >> 16) & 255) - ((g[i] >> 16) & 255)),
                    Math.max(Math.abs(((a[i] >> 8) & 255) - ((g[i] >> 8) & 255)), Math.abs((a[i] & 255) - (g[i] & 255))));
            worst = Math.max(worst, d);
            if (d > PIXEL_TOLERANCE) {
                differing++;
                diff[i] = 0xFFFF0000;
            } else {
                int grey = ((g[i] >> 16 & 255) + (g[i] >> 8 & 255) + (g[i] & 255)) / 12;   // dim golden as context
                diff[i] = 0xFF000000 | (grey << 16) | (grey << 8) | grey;
            }
        }
        double fraction = differing / (double) n;
        if (fraction > MAX_DIFFERING_FRACTION) {
            Path act = writeFailure(name + "-actual.png", actual);
            writeFailure(name + "-diff.png", Rgba.fromArgb(actual.width, actual.height, diff));
            fail(String.format("%s: %.2f%% of pixels differ by more than %d (allowed %.2f%%, worst %d); actual and diff (red = differing) in %s",
                    name, 100 * fraction, PIXEL_TOLERANCE, 100 * MAX_DIFFERING_FRACTION, worst, act.getParent().toAbsolutePath()));
        }
    }

    private static Path writeFailure(String file, InterleavedU8 img) throws IOException {
        Files.createDirectories(FAILURE_DIR);
        Path p = FAILURE_DIR.resolve(file);
        ImageFiles.writePng(img, p);
        return p;
    }
}
