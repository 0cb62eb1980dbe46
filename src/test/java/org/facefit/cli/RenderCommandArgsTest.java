package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.*;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Bad arguments and files are refused with one line before any OpenGL is touched. */
class RenderCommandArgsTest {
    @TempDir
    Path dir;

    private String[] run(int expectedCode, String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        String[] all = new String[args.length + 1];
        all[0] = "render";
        System.arraycopy(args, 0, all, 1, args.length);
        int code = Main.run(all, new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        String e = err.toString(StandardCharsets.UTF_8);
        assertEquals(expectedCode, code, "exit code; stderr: " + e);
        return new String[] {out.toString(StandardCharsets.UTF_8), e};
    }

    private static void oneLine(String err, String mustContain) {
        assertEquals(1, err.strip().lines().count(), "one line: " + err);
        assertTrue(err.contains(mustContain), "mentions '" + mustContain + "': " + err);
    }

    @Test
    void refusesBadArguments() {
        String out = dir.resolve("o.png").toString();
        oneLine(run(2)[1], "--out is required");
        oneLine(run(2, "--out", out, "--view", "diagonal")[1], "--view");
        oneLine(run(2, "--out", out, "--mode", "glossy")[1], "--mode");
        oneLine(run(2, "--out", out, "--size", "12")[1], "800x600");
        oneLine(run(2, "--out", out, "--size", "0x10")[1], "1..");
        oneLine(run(2, "--out", dir.resolve("missing/o.png").toString())[1], "does not exist");
        assertFalse(Files.exists(dir.resolve("o.png")));
    }

    @Test
    void refusesBadFilesNamingThemAndTheLine() throws Exception {
        String out = dir.resolve("o.png").toString();
        Path obj = dir.resolve("bad.obj");
        Files.writeString(obj, "v 0 0 0\nv 1 0 0\nf 1 2 9\n");
        oneLine(run(2, "--out", out, "--mesh", obj.toString())[1], "bad.obj");
        Path png = dir.resolve("bad.png");
        Files.writeString(png, "not an image");
        oneLine(run(2, "--out", out, "--texture", png.toString())[1], "bad.png");
        oneLine(run(2, "--out", out, "--mesh", dir.resolve("none.obj").toString())[1], "no such file");
        Path noUv = dir.resolve("nouv.obj");
        Files.writeString(noUv, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        oneLine(run(2, "--out", out, "--mesh", noUv.toString(), "--mode", "textured")[1], "texture coordinates");
    }

    @Test
    void helpListsEveryOption() {
        String usage = run(0, "--help")[0];
        for (String o : new String[] {"--out", "--mesh", "--texture", "--mode", "--wireframe", "--view", "--size"}) {
            assertTrue(usage.contains(o), "usage mentions " + o);
        }
    }
}
