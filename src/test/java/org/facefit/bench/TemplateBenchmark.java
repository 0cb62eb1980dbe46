package org.facefit.bench;

import java.util.concurrent.TimeUnit;
import org.facefit.data.EmbeddedData;
import org.facefit.deform.LaplacianDeformer;
import org.facefit.deform.RegionOfInterest;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.mesh.Subdivision;
import org.facefit.template.FeatureTemplate;
import org.facefit.template.HeadFeatures;
import org.facefit.template.MouthTemplate;
import org.facefit.template.TemplateApplier;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;

/**
 * One template drag step's deformation part on the generic head's mouth: handle targets from the
 * new parameters, right-hand side, two triangular solves per coordinate, positions written into
 * the mesh. The head is midpoint-subdivided {@code levels} times (3,260 → ~13k → ~52k → ~208k
 * vertices; same surface, ids of old vertices kept) and the region is a geodesic disc of
 * {@link #radius} around the mouth opening, so the region grows with the resolution.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class TemplateBenchmark {
    @Param({"0", "1", "2", "3"})
    public int levels;

    /** Geodesic radius of the region around the mouth opening, decimetres (the mouth is 0.5 dm wide). */
    @Param({"0.2", "0.3"})
    public double radius;

    @Param({"LEAST_SQUARES", "HARMONIC"})
    public LaplacianDeformer.Energy energy;

    private Mesh mesh;
    private TemplateApplier applier;
    private FeatureTemplate a, b;
    private boolean flip;

    @Setup(Level.Trial)
    public void setUp() {
        mesh = Subdivision.midpoint(EmbeddedData.genericHead(), levels);
        MeshTopology topo = MeshTopology.of(mesh);
        HeadFeatures.Feature mouth = HeadFeatures.mouth(mesh, topo);
        RegionOfInterest roi = RegionOfInterest.geodesic(mesh, topo, TemplateApplier.contourVertices(mouth.contour()), radius);
        long t0 = System.nanoTime();
        applier = TemplateApplier.precompute(mesh, topo, mouth.template(), mouth.contour(), roi,
                new LaplacianDeformer(LaplacianDeformer.Weights.COTANGENT).energy(energy));
        long t1 = System.nanoTime();
        a = mouth.template().copy();
        b = mouth.template().copy();
        b.setParameter("w_" + MouthTemplate.MIDDLE1, a.parameter("w_" + MouthTemplate.MIDDLE1) + 0.01);
        b.setParameter("h_" + MouthTemplate.MIDDLE2, a.parameter("h_" + MouthTemplate.MIDDLE2) + 0.01);
        System.out.printf("%n[template] levels=%d radius=%.1f energy=%s vertices=%d roi=%d handles=%d fixed=%d free=%d factorNnz=%d precompute=%.1f ms%n",
                levels, radius, energy, mesh.vertexCount(), roi.size(), applier.bindings().size(), roi.fixed().length,
                applier.deformer().freeCount(), applier.deformer().factorNonZeros(), (t1 - t0) / 1e6);
    }

    /** One drag step: alternate between two parameter sets so that every call really moves the mouth. */
    @Benchmark
    public long dragStepDeform() {
        flip = !flip;
        applier.apply(flip ? b : a);
        return mesh.positionsVersion();
    }
}
