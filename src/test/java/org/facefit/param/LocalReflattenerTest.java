package org.facefit.param;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.api.Test;

class LocalReflattenerTest {
    /** Unchanged positions: the window system is solved by the current values, up to round-off (UV units). */
    static final double TOL_UNCHANGED = 1e-12;
    /** Target error of the windowed approximation, texture pixels at 512². */
    static final double TOL_WINDOW_PX = 0.1;
    /** Texture size the pixel tolerance refers to (the flat domain is the unit square). */
    static final int TEXTURE = MouthDrag.SMALL_TEXTURE;
    /** Two solves of the same system (or M rows computed twice), round-off only. */
    static final double TOL_SAME = 1e-9;
    /** A drag worth testing moves the exact flattening by more than this, pixels at 512². */
    static final double MIN_DRAG_PX = 1;

    private record Flat(MouthDrag drag, Parameterizer par, double[] uv) {}

    private static Flat flat(MouthDrag d) {
        Parameterizer par = new Parameterizer();
        par.precompute(d.mesh.positions(), d.face, d.outer);
        double[] uv = new double[2 * d.mesh.vertexCount()];
        par.solve(d.circle, uv);
        return new Flat(d, par, uv);
    }

    private static double[] exact(MouthDrag d, double[] positions) {
        Parameterizer fresh = new Parameterizer();
        fresh.precompute(positions, d.face, d.outer);
        double[] uv = new double[2 * d.mesh.vertexCount()];
        fresh.solve(d.circle, uv);
        return uv;
    }

    @Test
    void unchangedPositionsReproduceTheCurrentSolution() {
        for (LocalReflattener.Mode mode : LocalReflattener.Mode.values()) {
            Flat f = flat(new MouthDrag(0));
            LocalReflattener lr = new LocalReflattener(f.par()).mode(mode);
            lr.precompute(f.drag().moved, LocalReflattener.DEFAULT_MARGIN);
            double[] uv = f.uv().clone();
            lr.solve(f.drag().mesh.positions(), f.drag().circle, uv);
            for (int v : f.drag().face.vertices()) {
                assertEquals(f.uv()[2 * v], uv[2 * v], TOL_UNCHANGED, mode + " u at " + v);
                assertEquals(f.uv()[2 * v + 1], uv[2 * v + 1], TOL_UNCHANGED, mode + " v at " + v);
            }
        }
    }

    /**
     * A solve to relative residual 1e-7 against a refactored (direct) solve of the same window
     * system, texture pixels at 512²: the tolerance the session uses moves the UVs by far less
     * than a hundredth of a pixel.
     */
    static final double TOL_ITERATED_PX = 0.01;

    @Test
    void startFromEarlierStepsNeedsNoIterationWhenTheDragReturns() {
        MouthDrag d = new MouthDrag(0);
        Flat f = flat(d);
        LocalReflattener lr = new LocalReflattener(f.par()).tolerance(1e-7);
        lr.precompute(d.moved, LocalReflattener.DEFAULT_MARGIN);
        double[] uv = f.uv().clone();
        double[] pa = d.deform(0.5), pb = d.deform(0.6);
        lr.solve(pa, d.circle, uv);
        lr.solve(pb, d.circle, uv);
        assertTrue(lr.lastStep().iterations() > 0, "a jump needs iterations");
        // back to a: the solution of two steps before is in the history
        lr.solve(pa, d.circle, uv);
        assertEquals(0, lr.lastStep().iterations(), "a return to an earlier frame needs no LU solve");
        assertFalse(lr.lastStep().refactored());
        double[] direct = f.uv().clone();
        LocalReflattener ref = new LocalReflattener(flat(d).par()).mode(LocalReflattener.Mode.REFACTOR);
        ref.precompute(d.moved, LocalReflattener.DEFAULT_MARGIN);
        ref.solve(pa, d.circle, direct);
        assertTrue(TEXTURE * d.maxDifference(uv, direct) < TOL_ITERATED_PX, TEXTURE * d.maxDifference(uv, direct) + " px");
        // a smooth drag from the extrapolated starts ends at the same flattening as a direct solve
        for (int k = 1; k <= 6; k++) lr.solve(d.deform(0.5 + 0.05 * k), d.circle, uv);
        ref.solve(d.deform(0.8), d.circle, direct);
        assertTrue(TEXTURE * d.maxDifference(uv, direct) < TOL_ITERATED_PX, TEXTURE * d.maxDifference(uv, direct) + " px");
    }

    @Test
    void mouthDragMatchesTheGlobalReflattenWithinATenthOfAPixel() {
        MouthDrag d = new MouthDrag(0);
        Flat f = flat(d);
        LocalReflattener lr = new LocalReflattener(f.par());
        lr.precompute(d.moved, LocalReflattener.DEFAULT_MARGIN);
        double[] uv = f.uv().clone();
        for (int s = 1; s <= 4; s++) lr.solve(d.deform(s / 4.0), d.circle, uv);
        double[] exact = exact(d, d.deform(1));
        assertTrue(TEXTURE * d.maxDifference(f.uv(), exact) > MIN_DRAG_PX, "the drag must move the flattening");
        double err = TEXTURE * d.maxDifference(uv, exact);
        assertTrue(err < TOL_WINDOW_PX, "windowed vs global: " + err + " px");
        // drag end: refactor and solve globally gives the exact flattening
        assertTrue(f.par().isDirty());
        f.par().commit();
        double[] committed = new double[uv.length];
        f.par().solve(d.circle, committed);
        assertEquals(0, d.maxDifference(committed, exact), TOL_SAME);
    }

    @Test
    void iterateAndRefactorAgree() {
        MouthDrag d = new MouthDrag(0);
        double[][] out = new double[2][];
        for (LocalReflattener.Mode mode : LocalReflattener.Mode.values()) {
            Flat f = flat(d);
            LocalReflattener lr = new LocalReflattener(f.par()).mode(mode);
            lr.precompute(d.moved, 3);
            double[] uv = f.uv().clone();
            lr.solve(d.deform(0.5), d.circle, uv);
            lr.solve(d.deform(1), d.circle, uv);
            out[mode.ordinal()] = uv;
        }
        assertEquals(0, d.maxDifference(out[0], out[1]), TOL_SAME);
    }

    @Test
    void onlyTheWindowIsWrittenAndItsOuterRingStaysFixed() {
        MouthDrag d = new MouthDrag(0);
        Flat f = flat(d);
        LocalReflattener lr = new LocalReflattener(f.par());
        lr.precompute(d.moved, 2);
        int[] window = lr.windowVertices(), ring = lr.fixedRing();
        assertTrue(ring.length > 0, "a window smaller than the region has an outer ring");
        for (int v : ring) assertTrue(Arrays.binarySearch(window, v) < 0, "ring vertex " + v + " inside the window");
        for (int v : d.moved) if (!Arrays.stream(d.outer).anyMatch(o -> o == v)) assertTrue(Arrays.binarySearch(window, v) >= 0, "moved vertex " + v + " not in the window");
        double[] uv = f.uv().clone();
        lr.solve(d.deform(1), d.circle, uv);
        boolean windowMoved = false;
        for (int v : d.face.vertices()) {
            boolean in = Arrays.binarySearch(window, v) >= 0;
            if (!in) {
                assertEquals(f.uv()[2 * v], uv[2 * v], 0.0, "u outside the window at " + v);
                assertEquals(f.uv()[2 * v + 1], uv[2 * v + 1], 0.0, "v outside the window at " + v);
            } else {
                windowMoved |= uv[2 * v] != f.uv()[2 * v];
            }
        }
        assertTrue(windowMoved);
    }

    @Test
    void aVertexOutsideTheMovedSetMayNotMove() {
        MouthDrag d = new MouthDrag(0);
        Flat f = flat(d);
        LocalReflattener lr = new LocalReflattener(f.par());
        lr.precompute(d.moved, 2);
        double[] p = d.deform(1);
        int far = d.outer[0];
        p[3 * far + 2] += 0.01;
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> lr.solve(p, d.circle, f.uv().clone()));
        assertTrue(e.getMessage().contains("vertex " + far), e.getMessage());
    }

    @Test
    void updatedMapperRowsEqualAFreshPrecompute() {
        MouthDrag d = new MouthDrag(0);
        Flat f = flat(d);
        ContourInterpolation interpRest = ContourInterpolation.chordLength(d.mesh.positions(), d.loops, d.controlsOnLoops);
        BarycentricMapper mapper = BarycentricMapper.precompute(f.uv(), d.face, d.loops, interpRest);
        double[] tex = d.texturePoints();
        double[] texUV = new double[f.uv().length];
        mapper.map(tex, texUV);
        LocalReflattener lr = new LocalReflattener(f.par());
        lr.precompute(d.moved, LocalReflattener.DEFAULT_MARGIN);
        double[] flat = f.uv().clone();
        double[] p = d.deform(1);
        lr.solve(p, d.circle, flat);
        ContourInterpolation interp = ContourInterpolation.chordLength(p, d.loops, d.controlsOnLoops);
        int[] window = lr.windowVertices();
        mapper.updateRows(window, flat, interp);
        mapper.mapRows(window, texUV);
        BarycentricMapper fresh = BarycentricMapper.precompute(flat, d.face, d.loops, interp);
        double[] freshUV = new double[texUV.length];
        fresh.map(tex, freshUV);
        boolean changed = false;
        for (int v : window) {
            for (int k = 0; k < fresh.controlCount(); k++) {
                assertEquals(fresh.coefficient(v, k), mapper.coefficient(v, k), TOL_SAME, "M(" + v + ", " + k + ")");
            }
            assertEquals(freshUV[2 * v], texUV[2 * v], TOL_SAME);
            assertEquals(freshUV[2 * v + 1], texUV[2 * v + 1], TOL_SAME);
        }
        // the drag did change those rows
        BarycentricMapper before = BarycentricMapper.precompute(f.uv(), d.face, d.loops, interpRest);
        for (int v : window) changed |= Math.abs(before.coefficient(v, 0) - fresh.coefficient(v, 0)) > TOL_SAME;
        assertTrue(changed);
    }

    @Test
    void updatingEveryRowEqualsAFreshPrecompute() {
        MouthDrag d = new MouthDrag(0);
        Flat f = flat(d);
        ContourInterpolation interp = ContourInterpolation.chordLength(d.mesh.positions(), d.loops, d.controlsOnLoops);
        BarycentricMapper mapper = BarycentricMapper.precompute(f.uv(), d.face, d.loops, interp);
        double[] other = exact(d, d.deform(1));
        mapper.updateRows(d.face.vertices(), other);
        BarycentricMapper fresh = BarycentricMapper.precompute(other, d.face, d.loops, interp);
        for (int v : d.face.vertices()) for (int k = 0; k < fresh.controlCount(); k += 5) {
            assertEquals(fresh.coefficient(v, k), mapper.coefficient(v, k), TOL_SAME);
        }
        assertFalse(fresh.controlCount() == 0);
    }
}
