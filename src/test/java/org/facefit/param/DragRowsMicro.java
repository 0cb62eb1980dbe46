package org.facefit.param;

/** Tuning probe: per-part single-thread cost of the split kernel. */
public final class DragRowsMicro {
    public static void main(String[] args) {
        int level = Integer.parseInt(args[0]);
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
        lr.precompute(d.moved, LocalReflattener.DEFAULT_MARGIN << level);
        int[] window = lr.windowVertices();
        mapper.updateRows(window, flat, ip, uv, window);
        DragRows dr = mapper.dragRowsForProbe();
        int n = Math.min(6000, window.length);
        if (args.length > 1) {
            long[] key = new long[window.length];
            for (int i = 0; i < window.length; i++) key[i] = ((long) dr.order(flat[2 * window[i]], flat[2 * window[i] + 1]) << 32) | window[i];
            java.util.Arrays.sort(key);
            window = new int[key.length];
            for (int i = 0; i < key.length; i++) window[i] = (int) key[i];
        }
        double[] out = new double[mapper.controlCount()];
        double[] acc = new double[dr.fixedControlCount()];
        MeanValueKernel.Scratch sc = new MeanValueKernel.Scratch(1000000);
        java.lang.management.ThreadMXBean tm = java.lang.management.ManagementFactory.getThreadMXBean();
        double sink = 0;
        for (int rep = 0; rep < 10; rep++) {
            long t0 = tm.getCurrentThreadCpuTime();
            for (int i = 0; i < n; i++) { int v = window[i]; sink += dr.movingPart.accumulate(flat[2 * v], flat[2 * v + 1], out, 0, sc); }
            long t1 = tm.getCurrentThreadCpuTime();
            for (int i = 0; i < n; i++) { int v = window[i]; sink += dr.addFixed(flat[2 * v], flat[2 * v + 1], out, 0, acc); }
            long t2 = tm.getCurrentThreadCpuTime();
            for (int i = 0; i < n; i++) { int v = window[i]; sink += dr.fixedPart.accumulate(flat[2 * v], flat[2 * v + 1], out, 0, sc); }
            long t3 = tm.getCurrentThreadCpuTime();
            System.out.printf("%d rows: moving %.2f ms (%d pos), fixed interp %.2f ms (%d controls), fixed exact %.2f ms (%d pos)%n", n,
                    (t1 - t0) / 1e6, dr.movingPart.count, (t2 - t1) / 1e6, dr.fixedControlCount(), (t3 - t2) / 1e6, dr.fixedPart.count);
        }
        System.out.println(sink);
    }
}
