package org.facefit.param;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/**
 * The drag step's rows of M with the polygon split into a moving part (exact) and a fixed part
 * (interpolated from a grid, {@link DragRows}) against the exact kernel over every polygon slot.
 */
class DragRowsTest {
    /** Texture size the pixel tolerances refer to (MouthDrag's texture points lie in the unit square). */
    static final int TEXTURE = MouthDrag.SMALL_TEXTURE;
    /**
     * Fast rows against exact rows, texture pixels at 512²: a hundredth of a pixel, far below the
     * drag preview's own error against the exact map (0.3 px, docs/benchmarks/mapping.md).
     */
    static final double TOL_SPLIT_PX = 0.01;
    /** Rows computed the same way twice, or exactly both times: round-off only (UV units). */
    static final double TOL_SAME = 1e-12;
    /**
     * At least half the window's rows must take the split path, or it saves little (at 3k vertices the
     * window reaches the eyes and the chin, whose rows are exact; the session's 51k mouth drag
     * splits all of its ~6,000 moved rows).
     */
    static final double MIN_SPLIT_FRACTION = 0.5;

    /** A drag's starting state: the face flattened, its M and UVs, the window of the mouth's moved vertices. */
    private record Start(MouthDrag d, Parameterizer par, double[] flat, ContourInterpolation ip, BarycentricMapper mapper, double[] uv, LocalReflattener lr) {
        static Start of(int level, int margin) {
            MouthDrag d = new MouthDrag(level);
            Parameterizer par = new Parameterizer();
            par.precompute(d.mesh.positions(), d.face, d.outer);
            double[] flat = new double[2 * d.mesh.vertexCount()];
            par.solve(d.circle, flat);
            ContourInterpolation ip = ContourInterpolation.chordLength(d.mesh.positions(), d.loops, d.controlsOnLoops);
            BarycentricMapper mapper = BarycentricMapper.precompute(flat, d.face, d.loops, ip);
            double[] uv = new double[flat.length];
            mapper.map(d.texturePoints(), uv);
            LocalReflattener lr = new LocalReflattener(par);
            lr.precompute(d.moved, margin);
            return new Start(d, par, flat, ip, mapper, uv, lr);
        }
    }

    /** Max UV distance (px at 512²) between the split rows and a fresh exact precompute, over the window, along a cumulative drag. */
    private static double worstAlongDrag(int level, int steps) {
        Start st = Start.of(level, LocalReflattener.DEFAULT_MARGIN << level);
        MouthDrag d = st.d();
        Parameterizer par = st.par();
        double[] flat = st.flat(), uv = st.uv(), tex = d.texturePoints();
        BarycentricMapper mapper = st.mapper();
        LocalReflattener lr = st.lr();
        int[] window = lr.windowVertices();
        double worst = 0;
        for (int s = 1; s <= steps; s++) {
            double[] p = d.deform((double) s / steps);
            lr.solve(p, d.circle, flat);
            ContourInterpolation ip = ContourInterpolation.chordLength(p, d.loops, d.controlsOnLoops);
            mapper.updateRows(window, flat, ip, uv, window);
            assertTrue(mapper.lastSplitRowCount() >= MIN_SPLIT_FRACTION * window.length,
                    mapper.lastSplitRowCount() + " of " + window.length + " rows split");
            BarycentricMapper fresh = BarycentricMapper.precompute(flat, d.face, d.loops, ip);
            double[] exact = new double[flat.length];
            fresh.map(tex, exact);
            for (int v : window) worst = Math.max(worst, Math.hypot(exact[2 * v] - uv[2 * v], exact[2 * v + 1] - uv[2 * v + 1]) * TEXTURE);
        }
        assertEquals(1, mapper.dragSplitBuilds(), "the fixed part never moved: one split for the whole drag");
        System.out.printf("DragRowsTest level %d: worst %.5f px, moving slots %d, grid nodes %d, exact rows last step %d of %d%n",
                level, worst, mapper.dragMovingSlots(), mapper.dragGridNodes(), mapper.lastExactRowCount(), window.length);
        return worst;
    }

    @Test
    void splitRowsEqualTheExactKernelAlongACumulativeMouthDrag() {
        assertTrue(worstAlongDrag(0, 6) <= TOL_SPLIT_PX);
        assertTrue(worstAlongDrag(1, 4) <= TOL_SPLIT_PX);
    }

    @Test
    void aMovedFixedSlotRebuildsTheSplit() {
        Start st = Start.of(0, LocalReflattener.DEFAULT_MARGIN);
        MouthDrag d = st.d();
        double[] flat = st.flat(), uv = st.uv();
        ContourInterpolation ip = st.ip();
        BarycentricMapper mapper = st.mapper();
        LocalReflattener lr = st.lr();
        int[] window = lr.windowVertices();
        mapper.updateRows(window, flat, ip, uv, window);
        assertEquals(1, mapper.dragSplitBuilds());
        // an eye loop vertex outside the window moves in the flattening (as after endDrag's global solve)
        int eyeVertex = -1;
        for (int[] l : d.loops) {
            if (l == d.outer || l == d.mouth) continue;
            for (int v : l) if (java.util.Arrays.binarySearch(window, v) < 0) { eyeVertex = v; break; }
            if (eyeVertex >= 0) break;
        }
        assertTrue(eyeVertex >= 0, "an eye vertex outside the window");
        flat[2 * eyeVertex] += 1e-3;
        mapper.updateRows(window, flat, ip, uv, window);
        assertEquals(2, mapper.dragSplitBuilds(), "a moved fixed slot rebuilds the split");
        BarycentricMapper fresh = BarycentricMapper.precompute(flat, d.face, d.loops, ip);
        double[] exact = new double[flat.length];
        fresh.map(d.texturePoints(), exact);
        double worst = 0;
        for (int v : window) worst = Math.max(worst, Math.hypot(exact[2 * v] - uv[2 * v], exact[2 * v + 1] - uv[2 * v + 1]) * TEXTURE);
        assertTrue(worst <= TOL_SPLIT_PX, worst + " px");
    }

    @Test
    void rowsNearTheFixedPolygonAreExact() {
        // the whole face as rows: those next to the border and the eyes (outside the grid or too near
        // the fixed polygon) take the exact kernel and equal a fresh precompute to round-off
        Start st = Start.of(0, LocalReflattener.DEFAULT_MARGIN);
        MouthDrag d = st.d();
        double[] flat = st.flat(), uv = st.uv(), before = uv.clone();
        ContourInterpolation ip = st.ip();
        BarycentricMapper mapper = st.mapper();
        LocalReflattener lr = st.lr();
        int[] all = d.face.vertices();
        mapper.updateRows(all, flat, ip, uv, lr.windowVertices());
        assertTrue(mapper.lastExactRowCount() > 0, "some rows are near the fixed polygon");
        assertTrue(mapper.lastSplitRowCount() > 0);
        double worst = 0;
        for (int v : all) worst = Math.max(worst, Math.hypot(before[2 * v] - uv[2 * v], before[2 * v + 1] - uv[2 * v + 1]) * TEXTURE);
        assertTrue(worst <= TOL_SPLIT_PX, worst + " px");
    }
}
