package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import org.facefit.data.EmbeddedData;
import org.facefit.tools.StartMapBuilder;
import org.junit.jupiter.api.Test;

/**
 * The start-up mapping bundled in the jar is the mapping the editor computes today for the embedded default
 * project: otherwise the first start of a build would show a head that jumps when the live mapping replaces it.
 */
class StartMapBundleTest {
    /** Largest UV difference of any vertex, texture pixels of the 512² photo. */
    static final double MAX_UV_PX = 0.05;
    /** Largest mean absolute difference of the rendering textures, 8-bit levels over all channels. */
    static final double MAX_MEAN_LEVELS = 0.25;
    /** Share of pixels allowed to differ by more than {@link #NEAR_LEVELS} in some channel. */
    static final double MAX_FAR_SHARE = 0.002;
    static final int NEAR_LEVELS = 8;
    static final String REGENERATE = "; regenerate it with `mvn -o -q -B test-compile && java -cp "
            + "target/classes:target/test-classes:$(cat cp.txt) org.facefit.tools.StartMapBuilder` after "
            + "`mvn -o -q dependency:build-classpath -Dmdep.outputFile=cp.txt` (docs/ui.md, first section)";

    @Test
    void bundledMappingIsTheFreshMappingOfTheDefaultProject() throws Exception {
        int n = EmbeddedData.genericHead().vertexCount();
        StartMapCache.Entry bundled = StartMapCache.bundled(n).orElse(null);
        assertTrue(bundled != null,
                StartMapCache.BUNDLED_RESOURCE + " is missing, damaged or not for the " + n + "-vertex head" + REGENERATE);
        StartMapCache.Entry fresh = StartMapBuilder.compute();
        BufferedImage a = bundled.texture(), b = fresh.texture();
        assertTrue(a.getWidth() == b.getWidth() && a.getHeight() == b.getHeight(),
                "bundled texture " + a.getWidth() + "x" + a.getHeight() + ", fresh " + b.getWidth() + "x" + b.getHeight() + REGENERATE);
        double uvPx = 0;
        for (int k = 0; k < fresh.uv().length; k += 2) {
            uvPx = Math.max(uvPx, Math.abs(fresh.uv()[k] - bundled.uv()[k]) * b.getWidth());
            uvPx = Math.max(uvPx, Math.abs(fresh.uv()[k + 1] - bundled.uv()[k + 1]) * b.getHeight());
        }
        assertTrue(uvPx <= MAX_UV_PX, String.format("bundled UVs differ from a fresh mapping by up to %.3f px (tolerance %.3f)%s",
                uvPx, MAX_UV_PX, REGENERATE));
        double sum = 0;
        long far = 0;
        for (int y = 0; y < b.getHeight(); y++) {
            for (int x = 0; x < b.getWidth(); x++) {
                int p = a.getRGB(x, y), q = b.getRGB(x, y), worst = 0;
                for (int sh = 0; sh <= 16; sh += 8) {
                    int d = Math.abs(((p >> sh) & 255) - ((q >> sh) & 255));
                    sum += d;
                    worst = Math.max(worst, d);
                }
                if (worst > NEAR_LEVELS) far++;
            }
        }
        double pixels = (double) b.getWidth() * b.getHeight(), mean = sum / (3 * pixels), farShare = far / pixels;
        assertTrue(mean <= MAX_MEAN_LEVELS && farShare <= MAX_FAR_SHARE, String.format(
                "bundled texture differs from a fresh one: mean %.3f levels (tolerance %.2f), "
                        + "%.4f of pixels by more than %d (tolerance %.4f)%s",
                mean, MAX_MEAN_LEVELS, farShare, NEAR_LEVELS, MAX_FAR_SHARE, REGENERATE));
    }
}
