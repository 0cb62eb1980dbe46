package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.*;

import boofcv.struct.image.InterleavedU8;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

@Tag("gl")
class RenderCommandGlTest {
    @TempDir
    Path dir;

    @Test
    void writesAPngOfTheRequestedSizeWithTheHeadInTheMiddle() throws Exception {
        Path out = dir.resolve("head.png");
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code = Main.run(new String[] {"render", "--out", out.toString(), "--size", "120x90", "--view", "three-quarter", "--mode", "textured", "--wireframe"},
                new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        assertEquals(0, code, err.toString(StandardCharsets.UTF_8));
        assertTrue(Files.size(out) > 0);
        InterleavedU8 img = ImageFiles.read(out);
        assertEquals(120, img.width);
        assertEquals(90, img.height);
        // The corner shows the background gradient's top colour; the centre shows the head, which differs from it.
        assertNotEquals(Rgba.get(img, 0, 0), Rgba.get(img, 60, 45));
    }

    @Test
    void textureWiderThanTheGpuAllowsIsRendered() throws Exception {
        Path tex = new HostileCorpus(dir).png("wide.png", 65535, 1);
        Path out = dir.resolve("wide-out.png");
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code = Main.run(new String[] {"render", "--texture", tex.toString(), "--mode", "textured", "--size", "64x64", "--out", out.toString()},
                new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        assertEquals(0, code, err.toString(StandardCharsets.UTF_8));
        assertEquals(64, ImageFiles.read(out).width);
    }

    /** Mean |Δ| per channel (0..255) below which two renders of the same head are the same picture. */
    static final double TOL_SAME_MEAN = 2;
    /** … and above which they are different pictures (the photo on the head's own UVs vs the mapped photo). */
    static final double MIN_DIFFERENT_MEAN = 4;

    @Test
    void byDefaultItRendersTheMappedProjectAsMapDoes() throws Exception {
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        PrintStream quiet = new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8);
        PrintStream e = new PrintStream(err, true, StandardCharsets.UTF_8);
        Path mapped = dir.resolve("mapped.png"), own = dir.resolve("own-uvs.png"), map = dir.resolve("map");
        assertEquals(0, Main.run(new String[] {"render", "--out", mapped.toString(), "--size", "96x96"}, quiet, e), err.toString());
        String[] unmapped = {"render", "--unmapped", "--mode", "textured", "--out", own.toString(), "--size", "96x96"};
        assertEquals(0, Main.run(unmapped, quiet, e), err.toString());
        String[] mapRun = {"map", "--out", map.toString(), "--size", "96x96", "--no-templates"};
        assertEquals(0, Main.run(mapRun, quiet, e), err.toString());
        InterleavedU8 a = ImageFiles.read(mapped), b = ImageFiles.read(map.resolve("front.png")), c = ImageFiles.read(own);
        assertTrue(meanDifference(a, b) < TOL_SAME_MEAN, "render = map's front view: " + meanDifference(a, b));
        assertTrue(meanDifference(a, c) > MIN_DIFFERENT_MEAN, "the head's own UVs give another picture: " + meanDifference(a, c));
    }

    static double meanDifference(InterleavedU8 a, InterleavedU8 b) {
        assertEquals(a.width, b.width);
        assertEquals(a.height, b.height);
        double sum = 0;
        for (int y = 0; y < a.height; y++) {
            for (int x = 0; x < a.width; x++) {
                int p = Rgba.get(a, x, y), q = Rgba.get(b, x, y);
                for (int s = 0; s < 24; s += 8) sum += Math.abs((p >> s & 0xff) - (q >> s & 0xff));
            }
        }
        return sum / (3.0 * a.width * a.height);
    }
}
