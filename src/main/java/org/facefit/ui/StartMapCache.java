package org.facefit.ui;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.DataInputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.net.URL;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import java.util.Optional;
import org.facefit.data.EmbeddedData;
import org.facefit.files.AtomicFiles;
import org.facefit.files.UserCache;
import org.facefit.image.io.ImageFiles;
import org.facefit.project.Project;

/**
 * The default project's mapping as the window last computed it, so that the next start shows the
 * textured (mapped) head in its first frame instead of the photo on the head's own UVs: the
 * per-vertex UVs of the fold-free map and the rendering texture (photo with the rest of the head
 * filled), in one file {@code start-map-KEY.bin} of the {@link UserCache} folder. KEY is a SHA-256 of
 * the code that maps the inputs and embeds them (the jar's size and time), or, run from a class folder,
 * of the folder's time and the inputs — the embedded head, photo and default project as bytes — so any
 * change to either reads as a miss and the window shows the {@linkplain #bundled bundled} mapping of the default
 * project (or, without one, the untextured head) and maps as before; the session the editor builds in the background replaces the
 * cached picture with identical numbers. A missing, stale or damaged file is ignored.
 */
public final class StartMapCache {
    /** The cached mapping: per-vertex UVs (u, v; 2 per vertex) and the rendering texture. */
    public record Entry(double[] uv, BufferedImage texture) {
    }

    static final int MAGIC = 0x46465331; // "FFS1"
    /** The default project's start-up mapping in the jar, in this cache's format. */
    public static final String BUNDLED_RESOURCE = "/org/facefit/data/start-map/default-start-map.bin";

    private StartMapCache() {
    }

    /** The cache file for the current inputs and code. */
    static Path file() throws IOException {
        return UserCache.folder().resolve("start-map-" + key() + ".bin");
    }

    /** The entry for this head, or empty (no file, other inputs, damaged, or not {@code vertexCount} UVs). */
    static Optional<Entry> read(int vertexCount) {
        try {
            Path f = file();
            if (!Files.isRegularFile(f)) return Optional.empty();
            return decode(Files.readAllBytes(f), vertexCount, f.toString());
        } catch (IOException | RuntimeException e) {
            return Optional.empty();
        }
    }

    /**
     * The mapping of the embedded default project bundled in the jar ({@link #BUNDLED_RESOURCE}, made by
     * {@code org.facefit.tools.StartMapBuilder}), or empty when it is missing, damaged or for another head: what
     * the first start of a build shows while its own cache is empty.
     */
    public static Optional<Entry> bundled(int vertexCount) {
        try (InputStream in = EmbeddedData.open(BUNDLED_RESOURCE)) {
            return decode(in.readAllBytes(), vertexCount, BUNDLED_RESOURCE);
        } catch (IOException | RuntimeException e) {
            return Optional.empty();
        }
    }

    /** Reads an entry in the cache's format, or empty if it is not one for {@code vertexCount} vertices. */
    public static Optional<Entry> decode(byte[] bytes, int vertexCount, String name) throws IOException {
        try (DataInputStream in = new DataInputStream(new ByteArrayInputStream(bytes))) {
            if (in.readInt() != MAGIC || in.readInt() != vertexCount) return Optional.empty();
            double[] uv = new double[2 * vertexCount];
            for (int i = 0; i < uv.length; i++) uv[i] = in.readDouble();
            byte[] png = in.readNBytes(in.readInt());
            return Optional.of(new Entry(uv, ImageFiles.toBufferedImage(ImageFiles.read(new ByteArrayInputStream(png), name))));
        }
    }

    /** An entry in the cache's format: magic, vertex count, the UVs as doubles, the texture's PNG length and bytes. */
    public static byte[] encode(Entry e) throws IOException {
        byte[] png = ImageFiles.pngBytes(ImageFiles.fromBufferedImage(e.texture()));
        java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream(16 * e.uv().length + png.length + 16);
        DataOutputStream d = new DataOutputStream(bytes);
        d.writeInt(MAGIC);
        d.writeInt(e.uv().length / 2);
        for (double x : e.uv()) d.writeDouble(x);
        d.writeInt(png.length);
        d.write(png);
        d.flush();
        return bytes.toByteArray();
    }

    /** Stores an entry (atomically; a failure only costs the next start its head); whether it was stored. */
    static boolean write(Entry e) {
        try {
            Path f = file();
            Files.createDirectories(f.getParent());
            byte[] bytes = encode(e);
            AtomicFiles.write(f, out -> out.write(bytes));
            return true;
        } catch (IOException | RuntimeException ex) {
            return false; // the cache is an optimisation: the next start maps as without it
        }
    }

    static String key() throws IOException {
        try {
            MessageDigest md = MessageDigest.getInstance("SHA-256");
            String code = codeIdentity();
            // A jar's size and time already stand for the inputs it embeds; a class folder's do not.
            if (!code.startsWith("jar ")) {
                for (String r : new String[] {EmbeddedData.HEAD_OBJ, EmbeddedData.PHOTO_PNG, Project.DEFAULT_PROJECT_RESOURCE}) {
                    try (InputStream in = EmbeddedData.open(r)) {
                        md.update(in.readAllBytes());
                    }
                }
            }
            md.update(code.getBytes(StandardCharsets.UTF_8));
            return HexFormat.of().formatHex(md.digest(), 0, 12);
        } catch (NoSuchAlgorithmException e) {
            throw new IOException("no SHA-256", e);
        }
    }

    /** The jar's (or class folder's) size and modification time: a rebuilt FaceFit never reads an older entry. */
    static String codeIdentity() throws IOException {
        try {
            URL where = StartMapCache.class.getProtectionDomain().getCodeSource().getLocation();
            Path p = Path.of(where.toURI());
            if (Files.isDirectory(p)) {
                Path mapping = p.resolve("org/facefit/mapping/MappingSession.class");
                return "classes " + Files.getLastModifiedTime(Files.exists(mapping) ? mapping : p).toMillis();
            }
            return "jar " + Files.size(p) + " " + Files.getLastModifiedTime(p).toMillis();
        } catch (java.net.URISyntaxException | RuntimeException e) {
            return "unknown";
        }
    }
}
