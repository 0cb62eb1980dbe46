package org.facefit.bench;

import boofcv.struct.image.InterleavedU8;
import java.util.concurrent.TimeUnit;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.facefit.render.Camera;
import org.facefit.render.OffscreenRenderer;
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
 * One offscreen frame (Mesa llvmpipe through GLFW Null + OSMesa, 4× MSAA or none, shaded three-quarter view)
 * of the embedded head (6,388 triangles) and of the head midpoint-subdivided three times (408,832
 * triangles): draw + glFinish, and draw + read back into an image.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class RenderFrameBenchmark {
    @Param({"head", "head-subdivided-3"})
    public String mesh;

    @Param({"800"})
    public int size;

    /** MSAA samples: 4 as in the render command and the golden images, 0 for none. */
    @Param({"4", "0"})
    public int samples;

    private OffscreenRenderer renderer;
    private Camera camera;

    @Setup(Level.Trial)
    public void setUp() {
        Mesh m = EmbeddedData.genericHead();
        if (mesh.equals("head-subdivided-3")) m = Subdivision.midpoint(m, 3);
        renderer = new OffscreenRenderer(samples);
        renderer.scene().setMesh(m);
        camera = Camera.of(Camera.Preset.THREE_QUARTER, Bounds.of(m));
        renderer.draw(camera, size, size);   // uploads once, outside the measurement
    }

    @Setup(Level.Iteration)
    public void bindToThisThread() {
        renderer.context().makeCurrent();
    }

    @Benchmark
    public void drawAndFinish() {
        renderer.draw(camera, size, size);
    }

    @Benchmark
    public InterleavedU8 drawAndReadBack() {
        return renderer.render(camera, size, size);
    }

    @TearDown(Level.Trial)
    public void tearDown() {
        renderer.context().makeCurrent();
        renderer.close();
    }
}
