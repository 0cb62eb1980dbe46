package org.facefit.landmarks;

import ai.onnxruntime.OnnxTensor;
import ai.onnxruntime.OrtEnvironment;
import ai.onnxruntime.OrtException;
import ai.onnxruntime.OrtSession;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.FloatBuffer;
import java.util.Map;
import org.facefit.data.EmbeddedData;
import org.facefit.settings.Settings;

/**
 * The three MediaPipe face models (Apache-2.0, converted from TFLite to ONNX; see the licence and
 * README beside them in the resources), loaded once into ONNX Runtime sessions and shared by every
 * detection. Thread-safe for concurrent {@code run*} calls (ONNX Runtime sessions are); close once.
 */
public final class FaceModels implements AutoCloseable {
    public static final String RESOURCE_DIR = "/org/facefit/data/models/";
    public static final String DETECTOR = RESOURCE_DIR + "face_detection_short_range.onnx";
    public static final String MESH = RESOURCE_DIR + "face_landmark.onnx";
    public static final String IRIS = RESOURCE_DIR + "iris_landmark.onnx";

    /** Intra-op threads per session unless the settings say otherwise: one (the models are small; docs/benchmarks/landmarks.md). */
    public static final int DEFAULT_THREADS = 1;
    /** Model input sizes in pixels (square). */
    public static final int DETECTOR_SIZE = 128, MESH_SIZE = 192, IRIS_SIZE = 64;

    private final OrtEnvironment env;
    private final OrtSession detector, mesh, iris;

    private FaceModels(OrtEnvironment env, OrtSession detector, OrtSession mesh, OrtSession iris) {
        this.env = env;
        this.detector = detector;
        this.mesh = mesh;
        this.iris = iris;
    }

    /**
     * Loads the three models from the jar's resources, each session on at most {@code threads}
     * threads. {@code spinning} lets ONNX Runtime's worker threads busy-wait between operators (lower
     * latency on an idle machine, CPU burnt on a shared one; docs/benchmarks/landmarks.md).
     */
    public static FaceModels load(int threads, boolean spinning) {
        prepareNatives();
        OrtEnvironment env = OrtEnvironment.getEnvironment();
        OrtSession d = null, m = null;
        try {
            d = open(env, DETECTOR, threads, spinning);
            m = open(env, MESH, threads, spinning);
            OrtSession i = open(env, IRIS, threads, spinning);
            return new FaceModels(env, d, m, i);
        } catch (OrtException e) {
            closeQuietly(d);
            closeQuietly(m);
            throw new IllegalStateException("cannot load the face models: " + e.getMessage(), e);
        }
    }

    /** Points ONNX Runtime at its native libraries in FaceFit's cache ({@link OrtNatives#prepare}); {@link #load} does it too. */
    public static void prepareNatives() {
        OrtNatives.prepare();
    }

    /** {@link #load(int, boolean)} with the threads and spinning of the settings ({@link Settings#landmarkThreads}). */
    public static FaceModels load() {
        return load(Settings.landmarkThreads(DEFAULT_THREADS), Settings.landmarkSpinning());
    }

    private static OrtSession open(OrtEnvironment env, String resource, int threads, boolean spinning) throws OrtException {
        byte[] bytes;
        try (InputStream in = EmbeddedData.open(resource)) {
            bytes = in.readAllBytes();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        try (OrtSession.SessionOptions o = new OrtSession.SessionOptions()) {
            o.setIntraOpNumThreads(threads);
            o.setInterOpNumThreads(1);
            o.setExecutionMode(OrtSession.SessionOptions.ExecutionMode.SEQUENTIAL);
            o.addConfigEntry("session.intra_op.allow_spinning", spinning ? "1" : "0");
            o.setOptimizationLevel(OrtSession.SessionOptions.OptLevel.ALL_OPT);
            return env.createSession(bytes, o);
        }
    }

    /** Detector on a [1,128,128,3] tensor in [-1,1]: {regressors [896×16], logits [896]}. */
    public float[][] runDetector(float[] input) { return run(detector, input, DETECTOR_SIZE); }

    /** Mesh model on a [1,192,192,3] tensor in [0,1]: {1404 coordinates, 1 presence logit}. */
    public float[][] runMesh(float[] input) { return run(mesh, input, MESH_SIZE); }

    /** Iris model on a [1,64,64,3] tensor in [0,1]: {213 eye-contour coordinates, 15 iris coordinates}. */
    public float[][] runIris(float[] input) { return run(iris, input, IRIS_SIZE); }

    private float[][] run(OrtSession s, float[] input, int size) {
        if (input.length != size * size * 3) throw new IllegalArgumentException("input has " + input.length + " values");
        String name = s.getInputNames().iterator().next();
        try (OnnxTensor t = OnnxTensor.createTensor(env, FloatBuffer.wrap(input), new long[] {1, size, size, 3});
             OrtSession.Result r = s.run(Map.of(name, t))) {
            float[][] out = new float[r.size()][];
            for (int i = 0; i < out.length; i++) {
                FloatBuffer b = ((OnnxTensor) r.get(i)).getFloatBuffer();
                out[i] = new float[b.remaining()];
                b.get(out[i]);
            }
            return orderByName(s, out);
        } catch (OrtException e) {
            throw new IllegalStateException("face model failed: " + e.getMessage(), e);
        }
    }

    /** Outputs in the order documented above (regressors/landmarks first), whatever order the file lists them. */
    private static float[][] orderByName(OrtSession s, float[][] out) {
        if (out.length == 2 && out[0].length < out[1].length) return new float[][] {out[1], out[0]};
        return out;
    }

    private static void closeQuietly(OrtSession s) {
        if (s == null) return;
        try {
            s.close();
        } catch (OrtException ignored) {
            // closing after a failed load; the load's own error is the one reported
        }
    }

    @Override
    public void close() {
        closeQuietly(detector);
        closeQuietly(mesh);
        closeQuietly(iris);
    }
}
