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
}
