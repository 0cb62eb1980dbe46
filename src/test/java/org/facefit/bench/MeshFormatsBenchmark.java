package org.facefit.bench;

import de.javagl.jgltf.model.AccessorFloatData;
import de.javagl.jgltf.model.AccessorIntData;
import de.javagl.jgltf.model.GltfModel;
import de.javagl.jgltf.model.MeshPrimitiveModel;
import de.javagl.jgltf.model.io.GltfModelReader;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.GlbWriter;
import org.facefit.mesh.io.GltfReader;
import org.facefit.mesh.io.MeshReadResult;
import org.facefit.mesh.io.StlReader;
import org.facefit.mesh.io.StlWriter;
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
 * STL and glTF on the 1.6 M-triangle head of {@link MeshLoadBenchmark}: FaceFit's readers (with
 * welding) and writers, and JglTF (de.javagl:jgltf-model) reading the same .glb into flat arrays, the
 * library FaceFit could have used instead. Figures: docs/benchmarks/io.md.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class MeshFormatsBenchmark {
    Path dir;
    Path stl;
    Path glb;
    Mesh mesh;

    @Setup(Level.Trial)
    public void setUp() throws IOException {
        dir = Files.createTempDirectory("facefit-bench");
        mesh = MeshLoadBenchmark.bigHead();
        stl = dir.resolve("head.stl");
        glb = dir.resolve("head.glb");
        StlWriter.write(mesh, stl);
        GlbWriter.write(mesh, null, glb);
    }

    @TearDown(Level.Trial)
    public void tearDown() throws IOException {
        try (var s = Files.list(dir)) {
            for (Path p : s.toList()) Files.delete(p);
        }
        Files.delete(dir);
    }

    @Benchmark
    public MeshReadResult readStlBinary() throws IOException {
        return StlReader.readWithWarnings(stl);
    }

    @Benchmark
    public MeshReadResult readGlb() throws IOException {
        return GltfReader.readWithWarnings(glb);
    }

    /** JglTF's model, then positions, UVs and indices copied out (no welding: less work than {@link #readGlb}). */
    @Benchmark
    public float[] readGlbJgltf() throws IOException {
        GltfModel model = new GltfModelReader().read(glb);
        MeshPrimitiveModel prim = model.getMeshModels().get(0).getMeshPrimitiveModels().get(0);
        AccessorFloatData p = (AccessorFloatData) prim.getAttributes().get("POSITION").getAccessorData();
        AccessorFloatData t = (AccessorFloatData) prim.getAttributes().get("TEXCOORD_0").getAccessorData();
        AccessorIntData idx = (AccessorIntData) prim.getIndices().getAccessorData();
        float[] out = new float[3 * p.getNumElements() + 2 * t.getNumElements()];
        int k = 0;
        for (int e = 0; e < p.getNumElements(); e++) for (int c = 0; c < 3; c++) out[k++] = p.get(e, c);
        for (int e = 0; e < t.getNumElements(); e++) for (int c = 0; c < 2; c++) out[k++] = t.get(e, c);
        int[] tri = new int[idx.getNumElements()];
        for (int i = 0; i < tri.length; i++) tri[i] = idx.get(i);
        out[0] += tri[tri.length - 1] * 0f;
        return out;
    }

    @Benchmark
    public Path writeStlBinary() throws IOException {
        Path p = dir.resolve("out.stl");
        StlWriter.write(mesh, p);
        return p;
    }

    @Benchmark
    public Path writeGlb() throws IOException {
        Path p = dir.resolve("out.glb");
        GlbWriter.write(mesh, null, p);
        return p;
    }
}
