package org.facefit.bench;

import java.util.concurrent.TimeUnit;
import org.facefit.anthropometry.AnthropometryTable;
import org.facefit.anthropometry.ConstraintSet;
import org.facefit.anthropometry.SourceSet;
import org.facefit.craft.CraftDrag;
import org.facefit.craft.CraftFace;
import org.facefit.craft.CraftOptions;
import org.facefit.craft.CraftRectifier;
import org.facefit.craft.PullDrag;
import org.facefit.craft.PullHandle;
import org.facefit.craft.PullMode;
import org.facefit.craft.RefinedDrag;
import org.facefit.craft.Refinement;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.FaceSpaces;
import org.facefit.facespace.ReferenceModel;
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
 * Crafting by pulling (second paper §3): one drag step of a nose-curve pull (β, FAE targets, the
 * Eq. 2 solve, the mode's rectification) and the start of a drag (ROI, SOI, FAE terms,
 * factorisation). The head is midpoint-subdivided {@code levels} times (3,260 → ~13k → ~51k
 * vertices, the curves refined through the new edge vertices); the face space exists in the
 * reference topology, so DIRECT solves at levels > 0 run in mode NONE; COARSE solves the pull on
 * the 3k level and carries the displacement up ({@link Refinement}).
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class CraftBenchmark {
    @Param({"0", "2"})
    public int levels;

    @Param({"NONE", "GLOBAL"})
    public PullMode mode;

    /**
     * COARSE: solved on the 3k level and carried up ({@link RefinedDrag}); DIRECT (pass
     * {@code -p solve=DIRECT -p mode=NONE}): on every fine vertex.
     */
    @Param({"COARSE"})
    public String solve;

    private Refinement refinement;

    private CraftFace face;
    private double[] positions;
    private ConstraintSet norms;
    private CraftRectifier rectifier;
    private CraftDrag drag;
    private PullHandle handle;
    private boolean flip;

    @Setup(Level.Trial)
    public void setUp() {
        ReferenceModel ref = ReferenceModel.embedded();
        boolean direct = solve.equals("DIRECT");
        if (direct && levels > 0 && mode != PullMode.NONE) {
            throw new IllegalStateException("DIRECT solves have no face space: use mode NONE");
        }
        refinement = Refinement.of(CraftFace.of(ref), levels);
        face = direct ? CraftFace.subdivided(ref, levels) : refinement.fine();
        positions = face.mesh().positions().clone();
        norms = AnthropometryTable.embedded().constraintSet(SourceSet.WEINBERG_2016, "F");
        rectifier = mode == PullMode.NONE ? null : new CraftRectifier(FaceSpaces.defaultSpace(), ref);
        int[] chain = (direct ? face : refinement.coarse()).curve(ContourCurve.NOSE);
        handle = PullHandle.curvePoint(ContourCurve.NOSE, chain.length / 2, chain[chain.length / 2]);
        long t0 = System.nanoTime();
        drag = start();
        long t1 = System.nanoTime();
        PullDrag d = drag instanceof RefinedDrag r ? r.coarseDrag() : (PullDrag) drag;
        System.out.printf("%n[craft] levels=%d mode=%s solve=%s vertices=%d roi=%d unknowns=%d constrained=%d faeTerms=%d"
                + " factorNnz=%d start=%.1f ms%n",
                levels, mode, solve, face.mesh().vertexCount(), d.roi().size(), d.roi().interior().length, d.constrained().length,
                d.fae().terms().size(), d.factorNonZeros(), (t1 - t0) / 1e6);
    }

    private CraftDrag start() {
        return solve.equals("DIRECT") ? new PullDrag(face, positions, handle, mode, CraftOptions.defaults(), norms, rectifier)
                : new RefinedDrag(refinement, positions, handle, mode, CraftOptions.defaults(), norms, rectifier);
    }

    /** One drag step, alternating between two pulls so every call really moves the face. */
    @Benchmark
    public double[] pullStep() {
        flip = !flip;
        return drag.step(flip ? new double[] {0, -0.02, 0.04} : new double[] {0, -0.021, 0.042});
    }

    /** The start of a drag: ROI, SOI, FAE terms and the factorisation of Eq. 2. */
    @Benchmark
    public CraftDrag dragStart() {
        return start();
    }
}
