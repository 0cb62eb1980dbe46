package org.facefit.param;

/** Tuning probe (not a test): split rows vs exact along a cumulative MouthDrag. Args: level steps. */
public final class DragRowsProbe {
    public static void main(String[] args) {
        int level = Integer.parseInt(args[0]), steps = Integer.parseInt(args[1]);
        MouthDrag d = new MouthDrag(level);
        Parameterizer par = new Parameterizer();
        par.precompute(d.mesh.positions(), d.face, d.outer);
        double[] flat = new double[2 * d.mesh.vertexCount()];
        par.solve(d.circle, flat);
        ContourInterpolation ip0 = ContourInterpolation.chordLength(d.mesh.positions(), d.loops, d.controlsOnLoops);
        BarycentricMapper mapper = BarycentricMapper.precompute(flat, d.face, d.loops, ip0);
        double[] tex = d.texturePoints();
        double[] uv = new double[flat.length];
        mapper.map(tex, uv);
        LocalReflattener lr = new LocalReflattener(par);
        lr.precompute(d.moved, LocalReflattener.DEFAULT_MARGIN << level);
        int[] window = lr.windowVertices();
        double worst = 0;
        double[] uvPlain = uv.clone();
        BarycentricMapper plain = BarycentricMapper.precompute(flat, d.face, d.loops, ip0);
        plain.map(tex, uvPlain);
        long tSplit = 0, tPlain = 0;
        for (int s = 1; s <= steps; s++) {
            double[] p = d.deform((double) s / steps);
            lr.solve(p, d.circle, flat);
            ContourInterpolation ip = ContourInterpolation.chordLength(p, d.loops, d.controlsOnLoops);
            long t0 = System.nanoTime();
            mapper.updateRows(window, flat, ip, uv, window);
            long t1 = System.nanoTime();
            plain.updateRows(window, flat, ip, uvPlain);
            long t2 = System.nanoTime();
            if (s > 1) { tSplit += t1 - t0; tPlain += t2 - t1; }
            double w = 0;
            for (int v : window) w = Math.max(w, Math.hypot(uvPlain[2 * v] - uv[2 * v], uvPlain[2 * v + 1] - uv[2 * v + 1]) * 512);
            worst = Math.max(worst, w);
        }
        com.sun.management.OperatingSystemMXBean os = (com.sun.management.OperatingSystemMXBean) java.lang.management.ManagementFactory.getOperatingSystemMXBean();
        int[] rows = java.util.Arrays.copyOf(window, Math.min(6000, window.length));
        ContourInterpolation ipl = ContourInterpolation.chordLength(d.deform(1), d.loops, d.controlsOnLoops);
        for (int rep = 0; rep < 3; rep++) {
            long c0 = os.getProcessCpuTime();
            for (int i = 0; i < 20; i++) mapper.updateRows(rows, flat, ipl, uv, window);
            long c1 = os.getProcessCpuTime();
            for (int i = 0; i < 20; i++) plain.updateRows(rows, flat, ipl, uvPlain);
            long c2 = os.getProcessCpuTime();
            System.out.printf("cpu per update of %d rows: split %.2f ms, plain %.2f ms%n", rows.length, (c1 - c0) / 20e6, (c2 - c1) / 20e6);
        }
        System.out.printf("level %d grid %d near %s: worst %.5f px, split %d exact %d of %d, moving slots %d of %d, grid nodes %d, split %.2f ms plain %.2f ms%n",
                level, DragRows.GRID_CELLS, DragRows.NEAR_CELLS, worst, mapper.lastSplitRowCount(), mapper.lastExactRowCount(), window.length,
                mapper.dragMovingSlots(), d.loops.stream().mapToInt(l -> l.length).sum(), mapper.dragGridNodes(), tSplit / 1e6 / (steps - 1), tPlain / 1e6 / (steps - 1));
    }
}
