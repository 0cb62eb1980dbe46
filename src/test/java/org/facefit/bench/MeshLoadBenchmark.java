package org.facefit.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.facefit.mesh.io.MeshIO;
import org.facefit.mesh.io.ObjReader;
import org.facefit.mesh.io.PlyReader;
import org.facefit.mesh.io.PlyWriter;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;

/**
 * Loading a large mesh: the generic head, midpoint-subdivided 4 times ({@link Subdivision}, 6388 × 4⁴
 * = 1,635,328 triangles, per-corner UVs), as OBJ (text) and as binary little-endian PLY (doubles).
 * Writes are measured too. Figures: docs/benchmarks/io.md.
 *
 * <p>{@link #main} is a peak-heap probe: run it under a given {@code -Xmx} to see whether one read fits.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class MeshLoadBenchmark {
    static final int LEVELS = 4;

    Path dir;
    Path obj;
    Path ply;
    Mesh mesh;

    static Mesh bigHead() {
        return Subdivision.midpoint(EmbeddedData.genericHead(), LEVELS);
    }

    @Setup(Level.Trial)
    public void setUp() throws IOException {
        dir = Files.createTempDirectory("facefit-bench");
        mesh = bigHead();
        obj = dir.resolve("head.obj");
        ply = dir.resolve("head.ply");
        MeshIO.writeObj(mesh, obj, "texture.png");
        PlyWriter.write(mesh, ply, PlyWriter.Encoding.BINARY_LITTLE_ENDIAN);
    }

    @TearDown(Level.Trial)
    public void tearDown() throws IOException {
        try (var s = Files.list(dir)) {
            for (Path p : s.toList()) Files.delete(p);
        }
        Files.delete(dir);
    }

    @Benchmark
    public Mesh readObj() throws IOException {
        return ObjReader.read(obj);
    }

    @Benchmark
    public Mesh readPlyBinary() throws IOException {
        return PlyReader.read(ply);
    }

    @Benchmark
    public Path writeObj() throws IOException {
        Path p = dir.resolve("out.obj");
        MeshIO.writeObj(mesh, p, "texture.png");
        return p;
    }

    @Benchmark
    public Path writePlyBinary() throws IOException {
        Path p = dir.resolve("out.ply");
        PlyWriter.write(mesh, p, PlyWriter.Encoding.BINARY_LITTLE_ENDIAN);
        return p;
    }

    /**
     * Peak-heap probe. {@code write DIR} writes DIR/head.obj and DIR/head.ply; {@code obj FILE} or
     * {@code ply FILE} reads one and prints the mesh size; run under {@code -Xmx…} to find what fits.
     */
    public static void main(String[] args) throws IOException {
        switch (args[0]) {
            case "write" -> {
                Mesh m = bigHead();
                Path d = Path.of(args[1]);
                MeshIO.writeObj(m, d.resolve("head.obj"), "texture.png");
                PlyWriter.write(m, d.resolve("head.ply"), PlyWriter.Encoding.BINARY_LITTLE_ENDIAN);
                System.out.println(m);
            }
            case "obj" -> System.out.println(ObjReader.read(Path.of(args[1])));
            case "ply" -> System.out.println(PlyReader.read(Path.of(args[1])));
            default -> throw new IllegalArgumentException(args[0]);
        }
    }
}
