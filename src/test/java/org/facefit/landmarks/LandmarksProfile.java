package org.facefit.landmarks;

import boofcv.struct.image.InterleavedU8;
import java.lang.management.ManagementFactory;

/**
 * Where the time of one suggestion goes: model loading, each model's inference on its own, the crops,
 * the whole pipeline; wall clock and process CPU time (ONNX Runtime computes on its own threads too).
 * Run: {@code java -cp target/test-classes:target/classes:… org.facefit.landmarks.LandmarksProfile [threads [reps [spinning]]]}.
 */
public final class LandmarksProfile {
    private LandmarksProfile() {
    }

    public static void main(String[] args) throws Exception {
        int threads = args.length > 0 ? Integer.parseInt(args[0]) : 2;
        int reps = args.length > 1 ? Integer.parseInt(args[1]) : 10;
        boolean spin = args.length > 2 && Boolean.parseBoolean(args[2]);
        System.out.println("threads " + threads + ", spinning " + spin);
        InterleavedU8 biden = Portraits.biden();
        long[] t = start();
        FaceModels m = FaceModels.load(threads, spin);
        report("load", t, 1);
        m.close();
        t = start();
        for (int i = 0; i < 3; i++) FaceModels.load(threads, spin).close();
        report("load (again)", t, 3);
        try (FaceModels models = FaceModels.load(threads, spin)) {
            float[] d = new float[FaceModels.DETECTOR_SIZE * FaceModels.DETECTOR_SIZE * 3];
            float[] me = new float[FaceModels.MESH_SIZE * FaceModels.MESH_SIZE * 3];
            float[] ir = new float[FaceModels.IRIS_SIZE * FaceModels.IRIS_SIZE * 3];
            for (int i = 0; i < 3; i++) { models.runDetector(d); models.runMesh(me); models.runIris(ir); }
            t = start();
            for (int i = 0; i < reps; i++) models.runDetector(d);
            report("detector", t, reps);
            t = start();
            for (int i = 0; i < reps; i++) models.runMesh(me);
            report("mesh", t, reps);
            t = start();
            for (int i = 0; i < reps; i++) models.runIris(ir);
            report("iris", t, reps);
            CropWindow w = new CropWindow(560, 400, 450, 0.2);
            t = start();
            for (int i = 0; i < reps; i++) w.tensor(biden, FaceModels.MESH_SIZE, 0f, 1f, false, false);
            report("crop 192²", t, reps);
            PhotoLandmarker pl = new PhotoLandmarker(models);
            PointSuggester s = PointSuggester.embedded();
            for (int i = 0; i < 2; i++) s.suggest(pl.landmarks(biden).require());
            t = start();
            for (int i = 0; i < reps; i++) s.suggest(pl.landmarks(biden).require());
            report("suggest (2.1 Mpixel)", t, reps);
        }
    }

    private static long[] start() {
        return new long[] {System.nanoTime(), cpu()};
    }

    private static long cpu() {
        return ((com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean()).getProcessCpuTime();
    }

    private static void report(String what, long[] t, int n) {
        double wall = (System.nanoTime() - t[0]) / 1e6 / n, cpu = (cpu() - t[1]) / 1e6 / n;
        System.out.printf("%-22s wall %8.1f ms   process CPU %8.1f ms%n", what, wall, cpu);
    }
}
