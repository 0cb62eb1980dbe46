package org.facefit.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.EnumMap;
import java.util.Map;
import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.facefit.project.Project;

/**
 * A/B tool for a shared machine (not a JMH benchmark): the same mouth drag as
 * {@link DragStepBenchmark}, timed by CPU time (the process's, so both cores' work counts; and the
 * calling thread's) as well as wall time, so a comparison is not swamped by other users' load.
 * {@code java -cp ... org.facefit.bench.DragStepCpu LEVEL [STEPS [sweep]]} (sweep: the
 * benchmark's {@code dragSweep} path instead of back and forth); also times texture-point moves
 * (a border point and a mouth point, as MappingBenchmark).
 */
public final class DragStepCpu {
    private DragStepCpu() {}

    public static void main(String[] args) {
        int level = Integer.parseInt(args[0]);
        if (args.length > 2 && args[2].equals("rows")) { rows(level, Integer.parseInt(args[1])); return; }
        int steps = args.length > 1 ? Integer.parseInt(args[1]) : 40;
        Mesh mesh = Subdivision.loop(EmbeddedData.genericHead(), level);
        MappingSession session = new MappingSession(Project.defaultProject(), mesh, 512, 512);
        session.solve();
        session.fitTemplates();
        double[] a = session.templateParameters(MappingSession.MOUTH), b = a.clone();
        b[0] *= 1.02;
        for (int i = 1; i < b.length; i++) b[i] += 0.002;
        ThreadMXBean tm = ManagementFactory.getThreadMXBean();
        com.sun.management.OperatingSystemMXBean os = (com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean();
        long w0 = System.nanoTime();
        session.setTemplateParameters(MappingSession.MOUTH, b);
        System.out.printf("level %d: first step %.1f ms wall%n", level, (System.nanoTime() - w0) / 1e6);
        boolean sweep = args.length > 2 && args[2].equals("sweep");
        for (int i = 0; i < steps; i++) session.setTemplateParameters(MappingSession.MOUTH, sweep ? DragStepBenchmark.sweep(a, b, i) : i % 2 == 0 ? a : b);
        Map<MappingSession.Stage, Long> sums = new EnumMap<>(MappingSession.Stage.class);
        long iterations = 0, refactors = 0;
        long p0 = os.getProcessCpuTime(), t0 = tm.getCurrentThreadCpuTime();
        w0 = System.nanoTime();
        for (int i = 0; i < steps; i++) {
            session.setTemplateParameters(MappingSession.MOUTH, sweep ? DragStepBenchmark.sweep(a, b, i) : i % 2 == 0 ? a : b);
            session.timingsNanos().forEach((k, v) -> sums.merge(k, v, Long::sum));
            var st = session.lastDragSolve();
            if (st != null) { iterations += st.iterations(); refactors += st.refactored() ? 1 : 0; }
        }
        double wall = (System.nanoTime() - w0) / 1e6 / steps;
        double proc = (os.getProcessCpuTime() - p0) / 1e6 / steps, thr = (tm.getCurrentThreadCpuTime() - t0) / 1e6 / steps;
        StringBuilder sb = new StringBuilder();
        for (MappingSession.Stage s : new MappingSession.Stage[] {MappingSession.Stage.DEFORM, MappingSession.Stage.FLAT_SOLVE, MappingSession.Stage.MAP_ROWS, MappingSession.Stage.REMAP}) {
            sb.append(String.format(" %s=%.2f", s.name().toLowerCase(), sums.getOrDefault(s, 0L) / 1e6 / steps));
        }
        System.out.printf((sweep ? "sweep " : "back and forth ") + "level %d drag step: wall %.2f ms, process CPU %.2f ms, thread CPU %.2f ms; wall stages%s; rows %d, window %d, window iterations %.2f per step, refactors %d%n",
                level, wall, proc, thr, sb, session.lastDragRowCount(), session.lastDragWindowUnknowns(), (double) iterations / steps, refactors);
        session.endDrag();
        int borderPoints = session.project().contour(org.facefit.correspond.FeatureContour.Name.FACE_BORDER).orElseThrow().size();
        for (String which : new String[] {"border", "mouth"}) {
            var c = session.project().correspondences().byId(session.controlIds()[which.equals("border") ? 3 : borderPoints + 3]);
            double x = c.texture().x(), y = c.texture().y();
            int n = 200;
            for (int i = 0; i < n; i++) session.moveTexturePoint(c.id(), x + (i % 2) * 0.5, y);
            t0 = tm.getCurrentThreadCpuTime();
            w0 = System.nanoTime();
            for (int i = 0; i < n; i++) session.moveTexturePoint(c.id(), x + (i % 2) * 0.5, y);
            System.out.printf("level %d remap %s point: wall %.3f ms, thread CPU %.3f ms%n", level, which,
                    (System.nanoTime() - w0) / 1e6 / n, (tm.getCurrentThreadCpuTime() - t0) / 1e6 / n);
        }
    }

    /** CPU time of BarycentricMapper.updateRows for 6,000 rows of the MouthDrag face (midpoint-subdivided level). */
    private static void rows(int level, int reps) {
        org.facefit.param.MouthDrag drag = new org.facefit.param.MouthDrag(level);
        org.facefit.param.Parameterizer par = new org.facefit.param.Parameterizer();
        par.precompute(drag.mesh.positions(), drag.face, drag.outer);
        double[] flat = new double[2 * drag.mesh.vertexCount()];
        par.solve(drag.circle, flat);
        org.facefit.param.ContourInterpolation ip = org.facefit.param.ContourInterpolation.chordLength(drag.mesh.positions(), drag.loops, drag.controlsOnLoops);
        org.facefit.param.BarycentricMapper m = org.facefit.param.BarycentricMapper.precompute(flat, drag.face, drag.loops, ip);
        int[] fv = drag.face.vertices();
        int n = Math.min(6000, fv.length);
        int[] rows = java.util.Arrays.copyOf(fv, n);
        int poly = 0;
        for (int[] l : drag.loops) poly += l.length;
        com.sun.management.OperatingSystemMXBean os = (com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean();
        for (int i = 0; i < reps; i++) m.updateRows(rows, flat);
        long p0 = os.getProcessCpuTime(), w0 = System.nanoTime();
        for (int i = 0; i < reps; i++) m.updateRows(rows, flat);
        double cpu = (os.getProcessCpuTime() - p0) / 1e6 / reps;
        System.out.printf("updateRows: %d rows x %d polygon vertices: process CPU %.2f ms (%.2f ns per row-vertex), wall %.2f ms%n",
                n, poly, cpu, cpu * 1e6 / ((double) n * poly), (System.nanoTime() - w0) / 1e6 / reps);
    }
}
