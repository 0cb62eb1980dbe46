package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.facefit.files.OutputFolder;
import org.facefit.mesh.io.MeshIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code map} killed (SIGKILL) at many moments of its run, in a process of its own: the output folder
 * always holds one complete run (the previous one or the new one: the same files, a readable head,
 * a parsable metrics.json, the completion marker), never a mix; the next complete run leaves no
 * temporary file or staging folder behind.
 */
class KilledMapRunTest {
    /** Kill points, as fractions of the duration of an uninterrupted run. */
    static final double[] KILL_AT = {0.1, 0.3, 0.5, 0.7, 0.85, 0.95, 1.0};

    @TempDir
    Path dir;

    private Process start(Path out) throws IOException {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> cmd = List.of(java, "-Xmx1g", "-cp", System.getProperty("java.class.path"), "org.facefit.launch.Launcher",
                "map", "--no-templates", "--no-untangle", "--size", "64x64", "--out", out.toString());
        return new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(dir.resolve("log.txt").toFile()).start();
    }

    private static Set<String> names(Path folder) throws IOException {
        try (Stream<Path> s = Files.list(folder)) {
            return new TreeSet<>(s.map(p -> p.getFileName().toString()).toList());
        }
    }

    /** The folder is one complete map output. */
    private static void assertComplete(Path out, Set<String> expected) throws IOException {
        assertEquals(expected, names(out), "the files of one complete run");
        assertTrue(MeshIO.read(out.resolve("head.obj")).vertexCount() > 0);
        assertTrue(new ObjectMapper().readTree(out.resolve("metrics.json").toFile()).has("withoutTemplates"));
    }

    @Test
    void killedRunsLeaveTheOldOrTheNewOutput() throws Exception {
        Path out = dir.resolve("m");
        long t0 = System.nanoTime();
        Process first = start(out);
        assertTrue(first.waitFor(120, TimeUnit.SECONDS), "first run finishes");
        assertEquals(0, first.exitValue(), Files.readString(dir.resolve("log.txt")));
        double seconds = (System.nanoTime() - t0) / 1e9;
        Set<String> expected = names(out);
        assertTrue(expected.contains(OutputFolder.MARKER) && expected.contains("head.obj"), expected.toString());
        for (double f : KILL_AT) {
            Process p = start(out);
            boolean ended = p.waitFor((long) (f * seconds * 1000), TimeUnit.MILLISECONDS);
            if (!ended) {
                p.destroyForcibly();
                p.waitFor();
            }
            assertComplete(out, expected);
        }
        Process last = start(out);
        assertTrue(last.waitFor(120, TimeUnit.SECONDS));
        assertEquals(0, last.exitValue(), Files.readString(dir.resolve("log.txt")));
        assertComplete(out, expected);
        try (Stream<Path> s = Files.walk(dir)) {
            List<String> left = s.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".tmp") || n.contains(".partial.") || n.contains(".old.")).toList();
            assertEquals(List.of(), left, "no temporary file or staging folder survives a complete run");
        }
        assertTrue(new File(out.toString()).isDirectory());
    }
}
