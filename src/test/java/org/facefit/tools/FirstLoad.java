package org.facefit.tools;

import ai.onnxruntime.OrtEnvironment;
import java.lang.management.ManagementFactory;
import org.facefit.landmarks.FaceModels;

/**
 * The first loading of the face models in a fresh JVM, in phases: ONNX Runtime's native library
 * (class loading, unpacking or reusing the cached copy), then the three sessions. Prints one line:
 * wall clock and process CPU per phase, and the JVM's uptime at the end. Run in a new process each time:
 * {@code java -cp target/facefit.jar:target/test-classes org.facefit.tools.FirstLoad}.
 */
public final class FirstLoad {
    private FirstLoad() {
    }

    public static void main(String[] args) {
        long w0 = System.nanoTime(), c0 = cpu();
        FaceModels.prepareNatives();
        OrtEnvironment.getEnvironment();
        long w1 = System.nanoTime(), c1 = cpu();
        FaceModels.load().close();
        long w2 = System.nanoTime(), c2 = cpu();
        System.out.printf("native %d ms (cpu %d), sessions %d ms (cpu %d), first load %d ms (cpu %d), jvm uptime %d ms%n",
                ms(w1 - w0), ms(c1 - c0), ms(w2 - w1), ms(c2 - c1), ms(w2 - w0), ms(c2 - c0),
                ManagementFactory.getRuntimeMXBean().getUptime());
    }

    private static long ms(long ns) {
        return Math.round(ns / 1e6);
    }

    private static long cpu() {
        return ((com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean()).getProcessCpuTime();
    }
}
