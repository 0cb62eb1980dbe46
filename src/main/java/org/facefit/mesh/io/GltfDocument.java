package org.facefit.mesh.io;

import org.facefit.files.InputFiles;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.net.URLDecoder;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Base64;

/**
 * A glTF 2.0 asset in memory: the JSON tree and its buffers (the GLB binary chunk, {@code data:}
 * URIs, or files next to the {@code .gltf}), with typed reads of accessors and buffer views. Every
 * index and range is checked, so a damaged file gives a {@link MeshFormatException} naming the
 * object ("accessor 3: …"), never an exception from deep inside.
 */
final class GltfDocument {
    static final int GLB_MAGIC = 0x46546C67; // "glTF"
    static final int CHUNK_JSON = 0x4E4F534A, CHUNK_BIN = 0x004E4942;
    static final int FLOAT = 5126, BYTE = 5120, UNSIGNED_BYTE = 5121, SHORT = 5122, UNSIGNED_SHORT = 5123, UNSIGNED_INT = 5125;
    /** Largest accessor without a buffer view (all zeros) accepted. */
    static final int MAX_ZERO_ELEMENTS = 1 << 24;
    private static final ObjectMapper MAPPER = new ObjectMapper();

    final String name;
    final JsonNode root;
    private final Path folder;
    private final ByteBuffer glbBin;
    private final ByteBuffer[] buffers;

    private GltfDocument(String name, JsonNode root, Path folder, ByteBuffer glbBin) throws IOException {
        this.name = name;
        this.root = root;
        this.folder = folder;
        this.glbBin = glbBin;
        this.buffers = new ByteBuffer[array("buffers").size()];
        JsonNode version = root.path("asset").path("version");
        if (!version.asText("").startsWith("2.")) throw error("asset.version is '" + version.asText("") + "'; only glTF 2.0 is read");
    }

    /** Reads a .gltf (JSON) or .glb (binary) file by its first bytes. */
    static GltfDocument read(Path file) throws IOException {
        byte[] all = InputFiles.readAllBytes(file);
        String name = MeshFormatException.name(file);
        Path folder = file.toAbsolutePath().getParent();
        ByteBuffer b = ByteBuffer.wrap(all).order(ByteOrder.LITTLE_ENDIAN);
        if (all.length >= 4 && b.getInt(0) == GLB_MAGIC) return glb(b, name, folder);
        return new GltfDocument(name, json(all, 0, all.length, name), folder, null);
    }

    private static GltfDocument glb(ByteBuffer b, String name, Path folder) throws IOException {
        if (b.capacity() < 20) throw MeshFormatException.atByte(name, 0, "GLB shorter than its 12-byte header and first chunk");
        int version = b.getInt(4);
        long length = b.getInt(8) & 0xFFFFFFFFL;
        if (version != 2) throw MeshFormatException.atByte(name, 4, "GLB version " + version + "; only 2 is read");
        if (length > b.capacity()) {
            throw MeshFormatException.atByte(name, 8, "GLB declares " + length + " bytes, the file has " + b.capacity());
        }
        JsonNode json = null;
        ByteBuffer bin = null;
        int at = 12;
        while (at + 8 <= length) {
            long chunkLength = b.getInt(at) & 0xFFFFFFFFL;
            int type = b.getInt(at + 4);
            if (at + 8 + chunkLength > length) {
                throw MeshFormatException.atByte(name, at, "chunk of " + chunkLength + " bytes runs past the end");
            }
            int start = at + 8;
            if (type == CHUNK_JSON && json == null) {
                json = json(b.array(), start, (int) chunkLength, name);
            } else if (type == CHUNK_BIN && bin == null) {
                bin = b.slice(start, (int) chunkLength).order(ByteOrder.LITTLE_ENDIAN);
            }
            at = start + (int) ((chunkLength + 3) & ~3L);
        }
        if (json == null) throw MeshFormatException.atByte(name, 12, "GLB without a JSON chunk");
        return new GltfDocument(name, json, folder, bin);
    }

    private static JsonNode json(byte[] b, int off, int len, String name) throws MeshFormatException {
        int start = off;
        if (len >= 3 && (b[off] & 0xFF) == 0xEF && (b[off + 1] & 0xFF) == 0xBB && (b[off + 2] & 0xFF) == 0xBF) start += 3;
        try {
            JsonNode n = MAPPER.readTree(new String(b, start, off + len - start, StandardCharsets.UTF_8));
            if (n == null || !n.isObject()) throw MeshFormatException.inFile(name, "glTF JSON is not an object");
            return n;
        } catch (JsonProcessingException e) {
            long line = e.getLocation() == null ? -1 : e.getLocation().getLineNr();
            String why = e.getOriginalMessage().lines().findFirst().orElse("bad JSON");
            throw line > 0 ? MeshFormatException.atLine(name, line, "glTF JSON: " + why)
                    : MeshFormatException.inFile(name, "glTF JSON: " + why);
        }
    }

    MeshFormatException error(String problem) {
        return MeshFormatException.inFile(name, problem);
    }

    /** A top-level array ("meshes", "nodes", …), empty when absent. */
    JsonNode array(String key) {
        JsonNode n = root.path(key);
        return n.isArray() ? n : MAPPER.createArrayNode();
    }

    /** Element {@code i} of a top-level array, checked. */
    JsonNode get(String key, int i, String from) throws MeshFormatException {
        JsonNode a = array(key);
        if (i < 0 || i >= a.size()) throw error(from + " refers to " + key + " " + i + " of " + a.size());
        return a.get(i);
    }

    private ByteBuffer buffer(int i) throws IOException {
        if (buffers[i] != null) return buffers[i];
        JsonNode bn = get("buffers", i, "a buffer view");
        long byteLength = bn.path("byteLength").asLong(-1);
        String uri = bn.path("uri").asText(null);
        ByteBuffer b;
        if (uri == null) {
            if (i != 0 || glbBin == null) throw error("buffer " + i + " has no uri and there is no GLB binary chunk");
            b = glbBin;
        } else if (uri.startsWith("data:")) {
            int comma = uri.indexOf(',');
            if (comma < 0 || !uri.substring(0, comma).endsWith(";base64")) throw error("buffer " + i + ": only base64 data URIs are read");
            try {
                b = ByteBuffer.wrap(Base64.getDecoder().decode(uri.substring(comma + 1)));
            } catch (IllegalArgumentException e) {
                throw error("buffer " + i + ": bad base64 data: " + e.getMessage());
            }
        } else {
            b = ByteBuffer.wrap(readRelative(uri, "buffer " + i));
        }
        if (byteLength < 0 || byteLength > b.capacity()) {
            throw error("buffer " + i + " declares " + byteLength + " bytes, its data has " + b.capacity());
        }
        buffers[i] = b.order(ByteOrder.LITTLE_ENDIAN);
        return buffers[i];
    }

    /** A file named by a relative URI next to the .gltf. */
    Path relative(String uri, String what) throws MeshFormatException {
        if (folder == null) throw error(what + ": '" + uri + "' cannot be found without a folder");
        try {
            return folder.resolve(URLDecoder.decode(uri.replace("+", "%2B"), StandardCharsets.UTF_8));
        } catch (IllegalArgumentException e) { // also InvalidPathException
            throw error(what + ": bad uri '" + uri + "'");
        }
    }

    private byte[] readRelative(String uri, String what) throws IOException {
        Path p = relative(uri, what);
        try {
            return InputFiles.readAllBytes(p);
        } catch (NoSuchFileException e) {
            throw error(what + ": file '" + uri + "' not found next to the glTF file");
        }
    }

    /** The bytes of a buffer view, as a little-endian slice. */
    ByteBuffer view(int i, String from) throws IOException {
        JsonNode v = get("bufferViews", i, from);
        int buffer = v.path("buffer").asInt(-1);
        ByteBuffer b = buffer(checkIndex(buffer, "buffers", "buffer view " + i));
        long off = v.path("byteOffset").asLong(0), len = v.path("byteLength").asLong(-1);
        if (off < 0 || len < 0 || off + len > b.capacity()) {
            throw error("buffer view " + i + " (offset " + off + ", length " + len + ") lies outside buffer " + buffer
                    + " of " + b.capacity() + " bytes");
        }
        return b.slice((int) off, (int) len).order(ByteOrder.LITTLE_ENDIAN);
    }

    private int checkIndex(int i, String key, String from) throws MeshFormatException {
        if (i < 0 || i >= array(key).size()) throw error(from + " refers to " + key + " " + i + " of " + array(key).size());
        return i;
    }

    static int components(String type) {
        return switch (type) {
            case "SCALAR" -> 1;
            case "VEC2" -> 2;
            case "VEC3" -> 3;
            case "VEC4", "MAT2" -> 4;
            case "MAT3" -> 9;
            case "MAT4" -> 16;
            default -> -1;
        };
    }

    private static int size(int componentType) {
        return switch (componentType) {
            case BYTE, UNSIGNED_BYTE -> 1;
            case SHORT, UNSIGNED_SHORT -> 2;
            case UNSIGNED_INT, FLOAT -> 4;
            default -> -1;
        };
    }

    /**
     * The values of accessor {@code i} as doubles, {@code count × components}; integer components are
     * mapped to 0–1 (or −1–1) when the accessor is {@code normalized}.
     */
    double[] floats(int i, int wantComponents, String what) throws IOException {
        JsonNode a = get("accessors", i, what);
        String at = "accessor " + i + " (" + what + ")";
        int comps = components(a.path("type").asText(""));
        if (comps != wantComponents) {
            throw error(at + " has type '" + a.path("type").asText("") + "', expected " + wantComponents + " components");
        }
        int ct = a.path("componentType").asInt(-1), cs = size(ct);
        if (cs < 0) throw error(at + " has an unknown componentType " + ct);
        if (a.has("sparse")) throw error(at + " is sparse, which is not read");
        int count = a.path("count").asInt(-1);
        if (count < 1) throw error(at + " has count " + count);
        if ((long) count * comps > Integer.MAX_VALUE - 16) throw error(at + " is too large: " + count);
        if (!a.has("bufferView")) { // all zeros, as the specification says; bounded, as nothing backs the count
            if (count > MAX_ZERO_ELEMENTS) throw error(at + " has no buffer view and a count of " + count);
            return new double[count * comps];
        }
        ByteBuffer v = view(a.path("bufferView").asInt(-1), at);
        int elem = cs * comps;
        int stride = get("bufferViews", a.path("bufferView").asInt(), at).path("byteStride").asInt(elem);
        long off = a.path("byteOffset").asLong(0);
        if (stride < elem || off < 0 || off + (long) stride * (count - 1) + elem > v.capacity()) {
            throw error(at + ": " + count + " elements of " + elem + " bytes (stride " + stride + ", offset " + off
                    + ") do not fit in its buffer view of " + v.capacity() + " bytes");
        }
        double[] out = new double[count * comps]; // after the range check: the data backs the count
        boolean norm = a.path("normalized").asBoolean(false);
        for (int e = 0; e < count; e++) {
            int p = (int) off + e * stride;
            for (int c = 0; c < comps; c++, p += cs) out[e * comps + c] = component(v, p, ct, norm);
        }
        return out;
    }

    private static double component(ByteBuffer v, int p, int ct, boolean norm) {
        return switch (ct) {
            case FLOAT -> v.getFloat(p);
            case UNSIGNED_BYTE -> norm ? (v.get(p) & 0xFF) / 255.0 : v.get(p) & 0xFF;
            case BYTE -> norm ? Math.max(v.get(p) / 127.0, -1) : v.get(p);
            case UNSIGNED_SHORT -> norm ? (v.getShort(p) & 0xFFFF) / 65535.0 : v.getShort(p) & 0xFFFF;
            case SHORT -> norm ? Math.max(v.getShort(p) / 32767.0, -1) : v.getShort(p);
            default -> v.getInt(p) & 0xFFFFFFFFL;
        };
    }

    /** Accessor {@code i} as non-negative integer indices (unsigned byte, short or int scalars). */
    int[] indices(int i, String what) throws IOException {
        JsonNode a = get("accessors", i, what);
        int ct = a.path("componentType").asInt(-1);
        if (ct != UNSIGNED_BYTE && ct != UNSIGNED_SHORT && ct != UNSIGNED_INT) {
            throw error("accessor " + i + " (" + what + ") has componentType " + ct + "; indices are unsigned byte, short or int");
        }
        double[] d = floats(i, 1, what);
        int[] out = new int[d.length];
        for (int k = 0; k < d.length; k++) {
            if (d[k] > Integer.MAX_VALUE) throw error("accessor " + i + " (" + what + ") index " + (long) d[k] + " is too large");
            out[k] = (int) d[k];
        }
        return out;
    }

    /** The bytes of an image: its buffer view, data URI or file. */
    byte[] imageBytes(int image) throws IOException {
        JsonNode im = get("images", image, "a texture");
        if (im.has("bufferView")) {
            ByteBuffer v = view(im.path("bufferView").asInt(-1), "image " + image);
            byte[] out = new byte[v.remaining()];
            v.get(out);
            return out;
        }
        String uri = im.path("uri").asText(null);
        if (uri == null) throw error("image " + image + " has neither a uri nor a buffer view");
        if (uri.startsWith("data:")) {
            int comma = uri.indexOf(',');
            try {
                return Base64.getDecoder().decode(uri.substring(comma + 1));
            } catch (IllegalArgumentException e) {
                throw error("image " + image + ": bad base64 data");
            }
        }
        return readRelative(uri, "image " + image);
    }
}
