package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.facefit.image.io.ImageFiles;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code render} of a texture just under the decoder's pixel limit (8192 × 8192 = 2^26 pixels), in a
 * child JVM with a 1 GB heap, measured by {@code /usr/bin/time}: it renders, its peak resident memory
 * (heap, native buffers and the GL driver's copy together) stays within {@link #MAX_RSS_KB}, and its
 * processor time (user + system, every thread) stays within {@link #MAX_SECONDS}. Processor time, not wall
 * time: on a machine busy with other work the wall time grows with the load, the work done does not; a
 * hang is caught by the {@link #HANG_SECONDS} wait.
 */
@Tag("gl")
class BigTextureRenderGlTest {
    static final int SIDE = 8192;
    /** The bound for any image: 1 GB. */
    static final long MAX_RSS_KB = 1L << 20;
    /** The bound for any hostile input. */
    static final double MAX_SECONDS = 30;
    /** Wall time after which the child counts as hung. */
    static final long HANG_SECONDS = 120;

    @TempDir
    Path dir;

    @Test
    void anImageJustUnderTheLimitRendersWithinAGigabyte() throws Exception {
        Path time = Path.of("/usr/bin/time");
        Assumptions.assumeTrue(Files.isExecutable(time), "needs /usr/bin/time to measure the child's peak memory");
        Path tex = new HostileCorpus(dir).png("big.png", SIDE, SIDE);
        Path out = dir.resolve("out.png"), stats = dir.resolve("time.txt"), log = dir.resolve("log.txt");
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> cmd = List.of(time.toString(), "-f", "%M %U %S", "-o", stats.toString(), java, "-Xmx1g",
                "-cp", System.getProperty("java.class.path"), "org.facefit.launch.Launcher",
                "render", "--texture", tex.toString(), "--mode", "textured", "--size", "400x400", "--out", out.toString());
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(log.toFile()).start();
        assertTrue(p.waitFor(HANG_SECONDS, TimeUnit.SECONDS), "render ends");
        assertEquals(0, p.exitValue(), Files.readString(log));
        InterleavedU8 img = ImageFiles.read(out);
        assertEquals(400, img.width);
        String[] m = Files.readString(stats).strip().split("\\s+");
        long rssKb = Long.parseLong(m[m.length - 3]);
        double seconds = Double.parseDouble(m[m.length - 2]) + Double.parseDouble(m[m.length - 1]);
        System.out.printf("render of %d x %d: peak RSS %d MB, %.1f s processor time%n", SIDE, SIDE, rssKb / 1024, seconds);
        assertTrue(rssKb <= MAX_RSS_KB, "peak RSS " + rssKb / 1024 + " MB");
        assertTrue(seconds < MAX_SECONDS, seconds + " s processor time");
    }
}
