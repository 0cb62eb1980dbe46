package org.facefit.landmarks;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import ai.onnxruntime.OrtEnvironment;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The cached copy of ONNX Runtime's native libraries: unpacked once, reused, a damaged file replaced, used by a new JVM. */
class OrtNativesTest {
    /** A child JVM gets this long to load ONNX Runtime on a loaded two-core machine. */
    private static final long CHILD_SECONDS = 120;

    @TempDir
    Path root;

    @Test
    void unpacksOnceThenReuses() throws IOException {
        assumeTrue(OrtNatives.platform().isPresent(), "no ONNX Runtime libraries for this platform");
        List<String> warnings = new ArrayList<>();
        OrtNatives.Prepared first = OrtNatives.cache(root, warnings::add).orElseThrow();
        assertEquals(OrtNatives.State.EXTRACTED, first.state());
        List<FileTime> times = new ArrayList<>();
        for (String lib : OrtNatives.LIBRARIES) times.add(Files.getLastModifiedTime(first.folder().resolve(System.mapLibraryName(lib))));
        OrtNatives.Prepared second = OrtNatives.cache(root, warnings::add).orElseThrow();
        assertEquals(OrtNatives.State.REUSED, second.state());
        assertEquals(first.folder(), second.folder());
        for (int i = 0; i < times.size(); i++) {
            String name = System.mapLibraryName(OrtNatives.LIBRARIES.get(i));
            assertEquals(times.get(i), Files.getLastModifiedTime(second.folder().resolve(name)), name + " was written again");
        }
        assertEquals(List.of(), warnings);
    }

    @Test
    void damagedFileIsReportedAndReplaced() throws IOException {
        assumeTrue(OrtNatives.platform().isPresent(), "no ONNX Runtime libraries for this platform");
        Path folder = OrtNatives.cache(root, s -> { }).orElseThrow().folder();
        Path lib = folder.resolve(System.mapLibraryName("onnxruntime"));
        byte[] good = Files.readAllBytes(lib);
        byte[] bad = good.clone();
        bad[bad.length / 2] ^= 0x5a;
        Files.write(lib, bad);
        List<String> warnings = new ArrayList<>();
        assertEquals(OrtNatives.State.REPLACED, OrtNatives.cache(root, warnings::add).orElseThrow().state());
        assertEquals(1, warnings.size(), warnings.toString());
        assertTrue(warnings.get(0).contains(lib.toString()) && warnings.get(0).contains("damaged"), warnings.get(0));
        assertTrue(java.util.Arrays.equals(good, Files.readAllBytes(lib)), "the damaged file was not restored");

        Path jni = folder.resolve(System.mapLibraryName("onnxruntime4j_jni"));
        Files.write(jni, new byte[] {1, 2, 3});
        warnings.clear();
        assertEquals(OrtNatives.State.REPLACED, OrtNatives.cache(root, warnings::add).orElseThrow().state());
        assertEquals(1, warnings.size(), warnings.toString());
        assertEquals(OrtNatives.State.REUSED, OrtNatives.cache(root, warnings::add).orElseThrow().state());
        assertEquals(1, warnings.size(), "a repaired cache still warns: " + warnings);
    }

    @Test
    void unwritableFolderFallsBackWithOneLine() throws IOException {
        assumeTrue(OrtNatives.platform().isPresent(), "no ONNX Runtime libraries for this platform");
        Path file = Files.writeString(root.resolve("not-a-folder"), "x");
        List<String> warnings = new ArrayList<>();
        assertTrue(OrtNatives.cache(file, warnings::add).isEmpty());
        assertEquals(1, warnings.size(), warnings.toString());
        assertTrue(warnings.get(0).contains(file.toString()), warnings.get(0));
    }

    /** Two fresh JVMs on the same cache: the first unpacks, the second loads the cached library (read from /proc/self/maps). */
    @Test
    void secondStartLoadsTheCachedLibrary() throws Exception {
        assumeTrue(OrtNatives.platform().isPresent() && Files.isReadable(Path.of("/proc/self/maps")), "needs Linux's /proc");
        for (int start = 1; start <= 2; start++) {
            List<String> out = runChild();
            assertEquals(2, out.size(), "start " + start + ": " + out);
            Path folder = Path.of(out.get(0));
            assertTrue(folder.startsWith(root.resolve("onnxruntime")), "start " + start + " loaded from " + out);
            assertTrue(out.get(1).contains(folder.resolve(System.mapLibraryName("onnxruntime")).toString()),
                    "start " + start + " mapped " + out.get(1));
        }
    }

    private List<String> runChild() throws IOException, InterruptedException {
        Path java = Path.of(System.getProperty("java.home"), "bin", "java");
        Process p = new ProcessBuilder(java.toString(), "-Dfacefit.cacheDir=" + root, "-cp", System.getProperty("java.class.path"),
                Probe.class.getName()).redirectErrorStream(true).start();
        assertTrue(p.waitFor(CHILD_SECONDS, TimeUnit.SECONDS), "the child JVM did not finish");
        String text = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertEquals(0, p.exitValue(), text);
        return text.lines().toList();
    }

    /** Child JVM: prepares the cache, starts ONNX Runtime, prints the folder and the mapped onnxruntime library. */
    static final class Probe {
        private Probe() {
        }

        public static void main(String[] args) throws IOException {
            OrtNatives.prepare();
            OrtEnvironment.getEnvironment();
            System.out.println(System.getProperty(OrtNatives.NATIVE_PATH));
            String lib = System.mapLibraryName("onnxruntime");
            System.out.println(Files.readAllLines(Path.of("/proc/self/maps")).stream()
                    .filter(l -> l.endsWith("/" + lib)).findFirst().orElse("not mapped"));
        }
    }
}
