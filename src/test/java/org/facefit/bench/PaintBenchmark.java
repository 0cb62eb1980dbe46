package org.facefit.bench;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.io.InputStream;
import java.util.EnumMap;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.facefit.paint.AnalogyMonitor;
import org.facefit.paint.ComponentPainting;
import org.facefit.paint.FaceComponent;
import org.facefit.paint.FacePainter;
import org.facefit.paint.FacePainting;
import org.facefit.paint.LandmarkFile;
import org.facefit.paint.PaintOptions;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;

/**
 * Painting the standard face's texture from the embedded portrait ({@link FacePainter#paint}, crafting paper §4) at
 * {@code size}² on {@code threads} threads. Each component's wall and thread-CPU time, as the painter records them,
 * are averaged over the measured calls and printed at the end of the trial (the machine is shared: CPU time is the
 * figure that does not depend on the other processes).
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class PaintBenchmark {
    @Param({"512"})
    public int size;

    @Param({"2", "1"})
    public int threads;

    private InterleavedU8 photo;
    private double[] landmarks;
    private Mesh face;
    private final EnumMap<FaceComponent, long[]> sums = new EnumMap<>(FaceComponent.class);
    private int calls;
    private long processCpu;
    private long wall;

    /** CPU time of the whole JVM (all threads, JIT and GC included). */
    private static long processCpuNanos() {
        var os = java.lang.management.ManagementFactory.getOperatingSystemMXBean();
        return os instanceof com.sun.management.OperatingSystemMXBean s ? s.getProcessCpuTime() : 0;
    }

    @Setup(Level.Trial)
    public void setUp() throws IOException {
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            photo = ImageFiles.read(in, "astronaut");
        }
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_LANDMARKS)) {
            landmarks = LandmarkFile.read(in, "astronaut landmarks");
        }
        face = EmbeddedData.genericHead();
    }

    @Benchmark
    public FacePainting paint() {
        long cpu0 = processCpuNanos();
        long t0 = System.nanoTime();
        FacePainting p = FacePainter.paint(photo, landmarks, face,
                PaintOptions.defaults().withTextureSize(size).withThreads(threads), AnalogyMonitor.NONE);
        calls++;
        processCpu += processCpuNanos() - cpu0;
        wall += System.nanoTime() - t0;
        for (ComponentPainting c : p.components()) {
            long[] s = sums.computeIfAbsent(c.component(), k -> new long[4]);
            s[0] += c.millis();
            s[1] += c.cpuMillis();
            s[2] = c.sourcePixels();
            s[3] = c.targetPixels();
        }
        return p;
    }

    @TearDown(Level.Trial)
    public void report() {
        System.out.println();
        System.out.printf(Locale.ROOT, "per component over %d calls (size %d, threads %d, load %.1f):%n", calls, size,
                threads, java.lang.management.ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage());
        long cpu = 0;
        for (var e : sums.entrySet()) {
            long[] s = e.getValue();
            cpu += s[1];
            System.out.printf(Locale.ROOT, "| %s | %d | %d | %.0f | %.0f |%n", e.getKey().fileName(), s[2], s[3],
                    s[0] / (double) calls, s[1] / (double) calls);
        }
        System.out.printf(Locale.ROOT, "components' CPU per call: %.0f ms; JVM CPU per call %.0f ms; wall %.0f ms%n",
                cpu / (double) calls, processCpu / 1e6 / calls, wall / 1e6 / calls);
    }
}
