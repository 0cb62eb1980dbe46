package org.facefit.settings;

import java.util.Locale;
import java.util.Optional;

/**
 * Every {@code facefit.*} system property FaceFit reads, in one place. Each accessor reads its
 * property when called, so a test may set a property before the code under test runs. The list is
 * documented in docs/ui.md ("System properties"); a property that is not listed here is not read.
 *
 * <ul>
 *   <li>{@code facefit.theme=light|dark} — theme for this run only.</li>
 *   <li>{@code facefit.screenshot=PATH} — save the whole window to PATH once the head is drawn, then exit.</li>
 *   <li>{@code facefit.timing=true} — print start-up milestones (ms since JVM start).</li>
 *   <li>{@code facefit.autosaveSeconds=N} — autosave interval for this run (overrides the preference).</li>
 *   <li>{@code facefit.recoveryDir=DIR} — where autosaved recovery copies go (overrides the preference).</li>
 *   <li>{@code facefit.warmup=false} — no throwaway drag at start-up to warm the JIT.</li>
 *   <li>{@code facefit.interactiveScale=0.1..1} — resolution of interactive frames (default ½).</li>
 *   <li>{@code facefit.viewSamples=N} — multisampling of the 3D view at rest.</li>
 *   <li>{@code facefit.offscreen.api=auto|osmesa|egl} — the offscreen OpenGL context.</li>
 *   <li>{@code facefit.debugPaint=true} — print the stack trace of a failed paint of the 3D view.</li>
 *   <li>{@code facefit.cacheDir=DIR} — the folder for FaceFit's rebuildable caches (e.g. the default face space).</li>
 *   <li>{@code facefit.depthModifier=ctrl|alt|meta|altgraph} — the key held while dragging a template curve to change its
 *       depth h (overrides the preference; default Ctrl).</li>
 *   <li>{@code facefit.landmarks.threads=N} — intra-op threads of each face-model session (default 1).</li>
 *   <li>{@code facefit.landmarks.spinning=true} — let the face models' worker threads busy-wait (default false).</li>
 * </ul>
 *
 * <p>One property of a library is read here too: {@code onnxruntime.native.path}, ONNX Runtime's folder of native
 * libraries (when given, FaceFit does not set it to its cached copy).
 */
public final class Settings {
    public static final String THEME = "facefit.theme";
    public static final String SCREENSHOT = "facefit.screenshot";
    public static final String TIMING = "facefit.timing";
    public static final String AUTOSAVE_SECONDS = "facefit.autosaveSeconds";
    public static final String RECOVERY_DIR = "facefit.recoveryDir";
    public static final String WARMUP = "facefit.warmup";
    public static final String INTERACTIVE_SCALE = "facefit.interactiveScale";
    public static final String VIEW_SAMPLES = "facefit.viewSamples";
    public static final String OFFSCREEN_API = "facefit.offscreen.api";
    public static final String DEBUG_PAINT = "facefit.debugPaint";
    public static final String CACHE_DIR = "facefit.cacheDir";
    public static final String DEPTH_MODIFIER = "facefit.depthModifier";
    public static final String LANDMARK_THREADS = "facefit.landmarks.threads";
    public static final String LANDMARK_SPINNING = "facefit.landmarks.spinning";
    public static final String ORT_NATIVE_PATH = "onnxruntime.native.path";

    private Settings() {
    }

    /** The theme asked for on the command line, lower case, if any. */
    public static Optional<String> theme() {
        return text(THEME).map(s -> s.toLowerCase(Locale.ROOT));
    }

    /** The path to save a screenshot of the window to, if any. */
    public static Optional<String> screenshot() {
        return text(SCREENSHOT);
    }

    public static boolean timing() {
        return flag(TIMING, false);
    }

    /** The autosave interval in seconds (at least 1) given on the command line, if any. */
    public static Optional<Integer> autosaveSeconds() {
        return text(AUTOSAVE_SECONDS).flatMap(Settings::parseInt).map(s -> Math.max(1, s));
    }

    public static Optional<String> recoveryDir() {
        return text(RECOVERY_DIR);
    }

    public static boolean warmup() {
        return flag(WARMUP, true);
    }

    /** The resolution of interactive frames relative to the view, in [0.1, 1]; ½ by default. */
    public static double interactiveScale() {
        Optional<String> t = text(INTERACTIVE_SCALE);
        if (t.isEmpty()) return 0.5;
        try {
            double v = Double.parseDouble(t.get());
            return Double.isFinite(v) ? Math.max(0.1, Math.min(1.0, v)) : 0.5;
        } catch (NumberFormatException e) {
            return 0.5;
        }
    }

    /** The multisampling of the 3D view at rest, or {@code fallback} when not given. */
    public static int viewSamples(int fallback) {
        return text(VIEW_SAMPLES).flatMap(Settings::parseInt).map(s -> Math.max(0, s)).orElse(fallback);
    }

    /** {@code auto}, {@code osmesa} or {@code egl} as given (lower case), {@code auto} when not given. */
    public static String offscreenApi() {
        return text(OFFSCREEN_API).map(s -> s.toLowerCase(Locale.ROOT)).orElse("auto");
    }

    public static boolean debugPaint() {
        return flag(DEBUG_PAINT, false);
    }

    /** The cache folder given on the command line, if any. */
    public static Optional<String> cacheDir() {
        return text(CACHE_DIR);
    }

    /** The depth-drag modifier given on the command line, lower case, if any. */
    public static Optional<String> depthModifier() {
        return text(DEPTH_MODIFIER).map(s -> s.toLowerCase(Locale.ROOT));
    }

    /** Intra-op threads per face-model session, at least 1, or {@code fallback} when not given. */
    public static int landmarkThreads(int fallback) {
        return text(LANDMARK_THREADS).flatMap(Settings::parseInt).map(s -> Math.max(1, s)).orElse(fallback);
    }

    /** Whether the face models' worker threads may busy-wait (default false). */
    public static boolean landmarkSpinning() {
        return flag(LANDMARK_SPINNING, false);
    }

    /** ONNX Runtime's folder of native libraries when given on the command line. */
    public static Optional<String> ortNativePath() {
        return text(ORT_NATIVE_PATH);
    }

    private static Optional<String> text(String key) {
        String v = System.getProperty(key);
        return v == null || v.isBlank() ? Optional.empty() : Optional.of(v.trim());
    }

    private static boolean flag(String key, boolean fallback) {
        return text(key).map(v -> fallback ? !v.equalsIgnoreCase("false") : v.equalsIgnoreCase("true")).orElse(fallback);
    }

    private static Optional<Integer> parseInt(String s) {
        try {
            return Optional.of(Integer.parseInt(s));
        } catch (NumberFormatException e) {
            return Optional.empty();
        }
    }
}
