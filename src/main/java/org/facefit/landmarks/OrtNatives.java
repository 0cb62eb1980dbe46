package org.facefit.landmarks;

import ai.onnxruntime.OrtEnvironment;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.JarURLConnection;
import java.net.URL;
import java.net.URLConnection;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.function.Consumer;
import java.util.jar.JarEntry;
import java.util.zip.CRC32;
import org.facefit.files.AtomicFiles;
import org.facefit.files.UserCache;
import org.facefit.settings.Settings;

/**
 * ONNX Runtime's two native libraries ({@code onnxruntime} and {@code onnxruntime4j_jni}) kept unpacked
 * in FaceFit's cache folder, so that a new JVM loads them from there instead of unpacking 22 MB from
 * the jar into a fresh temporary folder on every start (docs/benchmarks/landmarks.md). ONNX Runtime's
 * loader ({@code ai.onnxruntime.OnnxRuntime}) loads every library from the folder named by the system
 * property {@code onnxruntime.native.path} when it is set; {@link #prepare()} sets it before the first
 * session. The folder is {@code onnxruntime/VERSION-PLATFORM-CRC/} of the cache, CRC being the jar
 * entries' CRC-32s; each file is checked against its entry's size and CRC-32 on every start and
 * written atomically (temporary file and rename) when missing or damaged, so two processes starting at
 * once each see either no file or a complete one. Any problem leaves the property unset: ONNX Runtime
 * then unpacks the libraries as it always does.
 */
public final class OrtNatives {
    /** ONNX Runtime's own property: the folder it loads its native libraries from. */
    public static final String NATIVE_PATH = Settings.ORT_NATIVE_PATH;
    static final List<String> LIBRARIES = List.of("onnxruntime", "onnxruntime4j_jni");

    /** What {@link #cache} found: the folder, and whether it unpacked or replaced a file. */
    public enum State { REUSED, EXTRACTED, REPLACED }

    /** The folder holding both libraries and the state it was found in. */
    public record Prepared(Path folder, State state) {
    }

    private static boolean prepared;

    private OrtNatives() {
    }

    /**
     * Points ONNX Runtime at the cached libraries, unpacking them first when needed; once per JVM,
     * before the first {@link OrtEnvironment}. Does nothing when {@code onnxruntime.native.path} is
     * already given. Problems print one line on standard error and leave ONNX Runtime's own loading.
     */
    public static synchronized void prepare() {
        if (prepared) return;
        prepared = true;
        if (Settings.ortNativePath().isPresent()) return;
        try {
            cache(UserCache.folder().resolve("onnxruntime"), System.err::println)
                    .ifPresent(p -> System.setProperty(NATIVE_PATH, p.folder().toString()));
        } catch (RuntimeException e) {
            System.err.println("FaceFit: ONNX Runtime's native libraries are not cached (" + e + "); unpacking them as usual");
        }
    }

    /**
     * Makes sure {@code root}'s folder for this ONNX Runtime holds intact copies of both libraries.
     * Empty when the jar has no libraries for this platform or the folder cannot be written; a damaged
     * file is reported through {@code warn} (one line naming it) and replaced.
     */
    public static Optional<Prepared> cache(Path root, Consumer<String> warn) {
        Optional<String> platform = platform();
        if (platform.isEmpty()) return Optional.empty();
        try {
            Entry[] entries = new Entry[LIBRARIES.size()];
            StringBuilder key = new StringBuilder(version()).append('-').append(platform.get());
            for (int i = 0; i < entries.length; i++) {
                String name = System.mapLibraryName(LIBRARIES.get(i));
                URL url = OrtEnvironment.class.getResource("/ai/onnxruntime/native/" + platform.get() + "/" + name);
                if (url == null) return Optional.empty();
                entries[i] = entry(url, name);
                key.append('-').append(Long.toHexString(entries[i].crc));
            }
            Path folder = root.resolve(key.toString());
            State state = State.REUSED;
            for (Entry e : entries) {
                Path file = folder.resolve(e.name);
                if (Files.isRegularFile(file) && intact(file, e)) continue;
                if (Files.exists(file)) {
                    warn.accept("FaceFit: " + file + " is damaged (not " + e.size + " bytes with CRC-32 "
                            + Long.toHexString(e.crc) + "); unpacking it again");
                    state = State.REPLACED;
                } else if (state == State.REUSED) {
                    state = State.EXTRACTED;
                }
                extract(e, file);
            }
            return Optional.of(new Prepared(folder, state));
        } catch (IOException e) {
            warn.accept("FaceFit: cannot cache ONNX Runtime's native libraries in " + root + " (" + e.getMessage()
                    + "); unpacking them as usual");
            return Optional.empty();
        }
    }

    private record Entry(URL url, String name, long size, long crc) {
    }

    /** The entry's size and CRC-32 from the jar's directory when it is in a jar, else computed from its bytes. */
    private static Entry entry(URL url, String name) throws IOException {
        URLConnection c = url.openConnection();
        if (c instanceof JarURLConnection j) {
            c.setUseCaches(false);
            JarEntry e = j.getJarEntry();
            if (e.getSize() >= 0 && e.getCrc() >= 0) {
                j.getJarFile().close();
                return new Entry(url, name, e.getSize(), e.getCrc());
            }
        }
        try (InputStream in = url.openStream()) {
            CRC32 crc = new CRC32();
            long size = copy(in, OutputStream.nullOutputStream(), crc);
            return new Entry(url, name, size, crc.getValue());
        }
    }

    private static boolean intact(Path file, Entry e) throws IOException {
        if (Files.size(file) != e.size) return false;
        CRC32 crc = new CRC32();
        try (InputStream in = Files.newInputStream(file)) {
            copy(in, OutputStream.nullOutputStream(), crc);
        }
        return crc.getValue() == e.crc;
    }

    private static void extract(Entry e, Path file) throws IOException {
        CRC32 crc = new CRC32();
        AtomicFiles.write(file, out -> {
            try (InputStream in = e.url.openStream()) {
                copy(in, out, crc);
            }
            if (crc.getValue() != e.crc) throw new IOException("the jar's " + e.name + " does not match its CRC-32");
        });
    }

    private static long copy(InputStream in, OutputStream out, CRC32 crc) throws IOException {
        byte[] buf = new byte[1 << 16];
        long n = 0;
        for (int r; (r = in.read(buf)) > 0; n += r) {
            crc.update(buf, 0, r);
            out.write(buf, 0, r);
        }
        return n;
    }

    private static String version() {
        String v = OrtEnvironment.class.getPackage().getImplementationVersion();
        return v == null || v.isBlank() || !v.matches("[0-9A-Za-z._-]+") ? "ort" : v;
    }

    /** ONNX Runtime's name for this platform's folder of native libraries, e.g. {@code linux-x64}. */
    static Optional<String> platform() {
        String os = System.getProperty("os.name", "").toLowerCase(Locale.ROOT);
        String arch = System.getProperty("os.arch", "").toLowerCase(Locale.ROOT);
        String o = os.contains("mac") || os.contains("darwin") ? "osx" : os.contains("win") ? "win" : os.contains("nux") ? "linux" : null;
        String a = arch.equals("amd64") || arch.equals("x86_64") ? "x64" : arch.equals("aarch64") ? "aarch64" : null;
        return o == null || a == null ? Optional.empty() : Optional.of(o + "-" + a);
    }
}
