package org.facefit.tools;

import java.lang.management.ManagementFactory;
import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.facefit.project.Project;

/**
 * The default project's session precompute on the generic head Loop-subdivided LEVELS times, REPEAT
 * times in one JVM: wall and process CPU time of each, and the heap in use after a collection.
 * {@code java -cp target/facefit.jar src/test/java/org/facefit/tools/SessionPrecomputeTiming.java LEVELS REPEAT}
 */
public final class SessionPrecomputeTiming {
    private SessionPrecomputeTiming() {
    }

    public static void main(String[] args) {
        int levels = Integer.parseInt(args[0]), repeat = Integer.parseInt(args[1]);
        Mesh mesh = Subdivision.loop(EmbeddedData.genericHead(), levels);
        com.sun.management.OperatingSystemMXBean os =
                (com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean();
        for (int r = 0; r < repeat; r++) {
            MappingSession s = new MappingSession(Project.defaultProject(), mesh, 512, 512);
            long c0 = os.getProcessCpuTime(), t0 = System.nanoTime();
            s.precompute();
            long t1 = System.nanoTime(), c1 = os.getProcessCpuTime();
            System.gc();
            long heap = ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed();
            System.out.printf(java.util.Locale.ROOT,
                    "level %d (%d vertices) run %d: precompute %.0f ms wall, %.0f ms CPU; heap after GC %.0f MB%n", levels,
                    mesh.vertexCount(), r, (t1 - t0) / 1e6, (c1 - c0) / 1e6, heap / 1e6);
        }
    }
}
