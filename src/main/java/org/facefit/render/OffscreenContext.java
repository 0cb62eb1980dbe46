package org.facefit.render;

import static org.lwjgl.glfw.GLFW.*;

import java.util.ArrayList;
import java.util.List;
import org.facefit.settings.Settings;
import org.lwjgl.glfw.GLFWErrorCallback;
import org.lwjgl.opengl.GL;
import org.lwjgl.opengl.GL11C;
import org.lwjgl.opengl.GLCapabilities;
import org.lwjgl.system.Configuration;

/**
 * An OpenGL 3.3 core context with no display: GLFW's Null platform with the OSMesa context API
 * (Mesa's software rasterizer), or, if OSMesa cannot be had, the Null platform with EGL (Mesa's
 * surfaceless llvmpipe). The default framebuffer is a token 1×1 window; draw into an FBO
 * ({@link RenderTarget}).
 *
 * <p>GLFW and LWJGL's function loading are process-wide: one JVM holds at most one offscreen
 * context at a time, and it must not be mixed with an AWT GL canvas (whose tests run in a fork of
 * their own). All methods must be called on the thread that created the context.
 *
 * <p>Calling order: 1. {@link #create()} 2. GL calls on the same thread 3. {@link #close()}.
 */
public final class OffscreenContext implements AutoCloseable {

    /** Which context API served. */
    public enum Api { OSMESA, EGL }

    /** System property choosing the context API: {@code auto} (OSMesa, then EGL), {@code osmesa} or {@code egl}. */
    public static final String API_PROPERTY = Settings.OFFSCREEN_API;
    private static final String OSMESA_LIBRARY = "libOSMesa.so.8";
    private static boolean glLoaded;
    private static Api loadedApi;
    private static OffscreenContext current;

    private long window;
    private final Api api;
    private final GLCapabilities caps;
    private Thread owner;

    private OffscreenContext(long window, Api api, GLCapabilities caps) {
        this.window = window;
        this.api = api;
        this.caps = caps;
        this.owner = Thread.currentThread();
    }

    /**
     * Creates the context and makes it current on this thread.
     *
     * @throws GlUnavailableException with a one-line reason when neither OSMesa nor EGL gives a 3.3 core context
     */
    public static synchronized OffscreenContext create() {
        if (current != null) throw new IllegalStateException("an offscreen context is already open in this JVM; close it first");
        List<String> errors = new ArrayList<>();
        GLFWErrorCallback previous = glfwSetErrorCallback((code, description) ->
                errors.add(GLFWErrorCallback.getDescription(description)));
        try {
            List<Api> order = requestedOrder();
            if (loadedApi != null) {
                // LWJGL binds its GL function loader once per process.
                if (!order.contains(loadedApi)) throw new GlUnavailableException("this JVM already loaded OpenGL through " + loadedApi
                        + " and cannot switch to " + order);
                order = List.of(loadedApi);
            }
            List<String> reasons = new ArrayList<>();
            for (Api api : order) {
                errors.clear();
                OffscreenContext c = tryCreate(api, errors);
                if (c != null) {
                    current = c;
                    return c;
                }
                reasons.add(api + ": " + (errors.isEmpty() ? "failed" : String.join("; ", errors)));
            }
            throw new GlUnavailableException("no offscreen OpenGL 3.3 core context (" + String.join(" | ", reasons)
                    + "); install Mesa (libosmesa6 or libegl-mesa0)");
        } finally {
            GLFWErrorCallback cb = glfwSetErrorCallback(previous);
            if (cb != null) cb.free();
        }
    }

    private static List<Api> requestedOrder() {
        String v = Settings.offscreenApi();
        return switch (v) {
            case "osmesa" -> List.of(Api.OSMESA);
            case "egl" -> List.of(Api.EGL);
            case "auto" -> List.of(Api.OSMESA, Api.EGL);
            default -> throw new GlUnavailableException(API_PROPERTY + " must be auto, osmesa or egl, got '" + v + "'");
        };
    }

    private static OffscreenContext tryCreate(Api api, List<String> errors) {
        glfwInitHint(GLFW_PLATFORM, GLFW_PLATFORM_NULL);
        if (!glfwInit()) {
            errors.add("GLFW Null platform did not initialise");
            return null;
        }
        glfwDefaultWindowHints();
        glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
        glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
        glfwWindowHint(GLFW_CONTEXT_CREATION_API, api == Api.OSMESA ? GLFW_OSMESA_CONTEXT_API : GLFW_EGL_CONTEXT_API);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        // GLFW's OSMesa backend refuses forward-compatible requests; a core profile has no deprecated
        // functions anyway, so forward compatibility is asked for on EGL only.
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, api == Api.EGL ? GLFW_TRUE : GLFW_FALSE);
        long w = glfwCreateWindow(1, 1, "FaceFit offscreen", 0L, 0L);
        if (w == 0L) {
            glfwTerminate();
            return null;
        }
        glfwMakeContextCurrent(w);
        try {
            if (!glLoaded) {
                // Touching class GL would otherwise load the default libGL at once.
                Configuration.OPENGL_EXPLICIT_INIT.set(true);
                if (api == Api.OSMESA) {
                    // LWJGL 3.4 has no OSMesa binding of its own; point its GL loader at the library
                    // GLFW's OSMesa backend uses, so that function pointers come from the same Mesa.
                    Configuration.OPENGL_LIBRARY_NAME.set(OSMESA_LIBRARY);
                    GL.create(OSMESA_LIBRARY);
                } else {
                    GL.create(name -> glfwGetProcAddress(name));
                }
                glLoaded = true;
                loadedApi = api;
            }
            GLCapabilities caps = GL.createCapabilities(true);
            if (!caps.OpenGL33) {
                errors.add("context is only " + GL11C.glGetString(GL11C.GL_VERSION));
                GL.setCapabilities(null);
                glfwMakeContextCurrent(0L);
                glfwDestroyWindow(w);
                glfwTerminate();
                return null;
            }
            return new OffscreenContext(w, api, caps);
        } catch (RuntimeException | UnsatisfiedLinkError e) {
            errors.add(e.getMessage());
            glfwMakeContextCurrent(0L);
            glfwDestroyWindow(w);
            glfwTerminate();
            return null;
        }
    }

    /**
     * Makes the context current on the calling thread (which then owns it), e.g. when a thread pool
     * moves work between threads. Release it on the old thread first with {@link #release()}, or just
     * stop using that thread.
     */
    public synchronized void makeCurrent() {
        if (window == 0L) throw new IllegalStateException("offscreen context is closed");
        glfwMakeContextCurrent(window);
        GL.setCapabilities(caps);
        owner = Thread.currentThread();
    }

    /** Detaches the context from the calling thread. */
    public synchronized void release() {
        checkThread();
        GL.setCapabilities(null);
        glfwMakeContextCurrent(0L);
    }

    public Api api() { return api; }
    public GLCapabilities capabilities() { return caps; }

    /** GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)". */
    public String renderer() {
        checkThread();
        return GL11C.glGetString(GL11C.GL_RENDERER);
    }

    /** GL_VERSION of the context. */
    public String version() {
        checkThread();
        return GL11C.glGetString(GL11C.GL_VERSION);
    }

    private void checkThread() {
        if (window == 0L) throw new IllegalStateException("offscreen context is closed");
        if (Thread.currentThread() != owner) throw new IllegalStateException("offscreen context used from thread "
                + Thread.currentThread().getName() + ", created on " + owner.getName());
    }

    @Override
    public synchronized void close() {
        if (window == 0L) return;
        checkThread();
        GL.setCapabilities(null);
        glfwMakeContextCurrent(0L);
        glfwDestroyWindow(window);
        glfwTerminate();
        window = 0L;
        synchronized (OffscreenContext.class) {
            if (current == this) current = null;
        }
    }
}
