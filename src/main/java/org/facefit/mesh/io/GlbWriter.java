package org.facefit.mesh.io;

import boofcv.struct.image.InterleavedU8;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;
import org.facefit.files.AtomicFiles;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Material;
import org.facefit.mesh.Mesh;

/**
 * Writes a mesh as binary glTF 2.0 ({@code .glb}), atomically: one node, one mesh, one triangle
 * primitive with {@code POSITION}, {@code NORMAL} (the mesh's, or area-weighted vertex normals),
 * {@code TEXCOORD_0} (when the mesh has UVs; {@code v_glTF = 1 − v}) and 32-bit indices, and one
 * material whose base colour is the given texture, embedded as PNG in the binary chunk.
 *
 * <p>glTF has one index per corner for all attributes, so a vertex whose corners carry different UVs
 * or normals (a seam) is split: glTF vertex {@code i < #V} is mesh vertex {@code i} with its first
 * corner's attributes, and the other combinations follow. {@link GltfReader} welds them back in that
 * order, so a round trip keeps the vertex numbering.
 */
public final class GlbWriter {
    private static final ObjectMapper MAPPER = new ObjectMapper();
    private static final int ARRAY_BUFFER = 34962, ELEMENT_ARRAY_BUFFER = 34963;

    private record Corner(int vertex, int uv, int normal) {
    }

    private GlbWriter() {
    }

    /** Writes {@code mesh}, textured with {@code texture} when it is not null. */
    public static void write(Mesh mesh, InterleavedU8 texture, Path file) throws IOException {
        FiniteValues.require(mesh, file.toString());
        byte[] png = texture == null ? null : ImageFiles.pngBytes(texture);
        AtomicFiles.write(file, out -> write(mesh, png, out));
    }

    /** Writes the GLB to {@code out} (not closed); {@code png}: the encoded texture, or null. */
    static void write(Mesh mesh, byte[] png, OutputStream out) throws IOException {
        int nv = mesh.vertexCount(), nc = 3 * mesh.triangleCount();
        boolean hasUv = mesh.hasTexCoords();
        double[] normals = mesh.hasNormals() ? mesh.normals() : vertexNormals(mesh);
        int[] normalCorners = mesh.hasNormals() ? mesh.triangleNormals() : mesh.triangles();
        int[] src = new int[nv + 16], srcUv = new int[nv + 16], srcN = new int[nv + 16];
        Arrays.fill(srcUv, 0, nv, -2);
        Map<Corner, Integer> extra = new HashMap<>();
        int[] indices = new int[nc];
        int count = nv;
        for (int v = 0; v < nv; v++) src[v] = v;
        int[] tri = mesh.triangles();
        for (int c = 0; c < nc; c++) {
            int v = tri[c], t = hasUv ? mesh.triangleTexCoords()[c] : -1, n = normalCorners[c];
            if (srcUv[v] == -2) {
                srcUv[v] = t;
                srcN[v] = n;
                indices[c] = v;
            } else if (srcUv[v] == t && srcN[v] == n) {
                indices[c] = v;
            } else {
                Integer known = extra.get(new Corner(v, t, n));
                if (known == null) {
                    if (count == src.length) {
                        int len = count + (count >> 1);
                        src = Arrays.copyOf(src, len);
                        srcUv = Arrays.copyOf(srcUv, len);
                        srcN = Arrays.copyOf(srcN, len);
                    }
                    src[count] = v;
                    srcUv[count] = t;
                    srcN[count] = n;
                    known = count++;
                    extra.put(new Corner(v, t, n), known);
                }
                indices[c] = known;
            }
        }
        int vertexBytes = 12 * count, uvBytes = hasUv ? 8 * count : 0, indexBytes = 4 * nc, pngBytes = png == null ? 0 : png.length;
        long binLength = 2L * vertexBytes + uvBytes + indexBytes + pad4(pngBytes);
        if (binLength > Integer.MAX_VALUE - 64) throw new IOException("mesh too large for one GLB buffer");
        ByteBuffer bin = ByteBuffer.allocate((int) binLength).order(ByteOrder.LITTLE_ENDIAN);
        double[] p = mesh.positions();
        float[] min = {Float.MAX_VALUE, Float.MAX_VALUE, Float.MAX_VALUE}, max = {-Float.MAX_VALUE, -Float.MAX_VALUE, -Float.MAX_VALUE};
        for (int i = 0; i < count; i++) {
            for (int k = 0; k < 3; k++) {
                float f = (float) p[3 * src[i] + k];
                min[k] = Math.min(min[k], f);
                max[k] = Math.max(max[k], f);
                bin.putFloat(f);
            }
        }
        for (int i = 0; i < count; i++) {
            int n = srcN[i];
            double x = n < 0 ? 0 : normals[3 * n], y = n < 0 ? 0 : normals[3 * n + 1], z = n < 0 ? 1 : normals[3 * n + 2];
            double len = Math.sqrt(x * x + y * y + z * z);
            if (!(len > 0)) {
                x = 0;
                y = 0;
                z = 1;
                len = 1;
            }
            bin.putFloat((float) (x / len)).putFloat((float) (y / len)).putFloat((float) (z / len));
        }
        if (hasUv) {
            double[] uv = mesh.texCoords();
            for (int i = 0; i < count; i++) {
                int t = srcUv[i];
                bin.putFloat(t < 0 ? 0f : (float) uv[2 * t]).putFloat(t < 0 ? 0f : (float) (1 - uv[2 * t + 1]));
            }
        }
        for (int i : indices) bin.putInt(i);
        if (png != null) bin.put(png);
        byte[] json = json(mesh, count, nc, hasUv, png, min, max, (int) binLength).getBytes(StandardCharsets.UTF_8);
        int jsonLength = pad4(json.length);
        ByteBuffer head = ByteBuffer.allocate(20).order(ByteOrder.LITTLE_ENDIAN);
        head.putInt(GltfDocument.GLB_MAGIC).putInt(2).putInt(12 + 8 + jsonLength + 8 + (int) binLength);
        head.putInt(jsonLength).putInt(GltfDocument.CHUNK_JSON);
        out.write(head.array());
        out.write(json);
        for (int i = json.length; i < jsonLength; i++) out.write(' ');
        ByteBuffer binHead = ByteBuffer.allocate(8).order(ByteOrder.LITTLE_ENDIAN).putInt((int) binLength).putInt(GltfDocument.CHUNK_BIN);
        out.write(binHead.array());
        out.write(bin.array());
        out.flush();
    }

    private static int pad4(int n) {
        return (n + 3) & ~3;
    }

    private static String json(Mesh mesh, int count, int corners, boolean hasUv, byte[] png, float[] min, float[] max, int binLength) {
        ObjectNode root = MAPPER.createObjectNode();
        root.putObject("asset").put("version", "2.0").put("generator", "FaceFit");
        root.put("scene", 0);
        root.putArray("scenes").addObject().putArray("nodes").add(0);
        root.putArray("nodes").addObject().put("mesh", 0).put("name", "head");
        ObjectNode prim = root.putArray("meshes").addObject().put("name", "head").putArray("primitives").addObject();
        ObjectNode attrs = prim.putObject("attributes").put("POSITION", 0).put("NORMAL", 1);
        if (hasUv) attrs.put("TEXCOORD_0", 2);
        int indexAccessor = hasUv ? 3 : 2;
        prim.put("indices", indexAccessor).put("mode", 4);
        ArrayNode views = root.putArray("bufferViews");
        ArrayNode accessors = root.putArray("accessors");
        int offset = 0;
        offset = view(views, offset, 12 * count, ARRAY_BUFFER);
        ObjectNode pos = accessor(accessors, 0, GltfDocument.FLOAT, count, "VEC3");
        ArrayNode mn = pos.putArray("min"), mx = pos.putArray("max");
        for (int k = 0; k < 3; k++) {
            mn.add(min[k]);
            mx.add(max[k]);
        }
        offset = view(views, offset, 12 * count, ARRAY_BUFFER);
        accessor(accessors, 1, GltfDocument.FLOAT, count, "VEC3");
        if (hasUv) {
            offset = view(views, offset, 8 * count, ARRAY_BUFFER);
            accessor(accessors, 2, GltfDocument.FLOAT, count, "VEC2");
        }
        offset = view(views, offset, 4 * corners, ELEMENT_ARRAY_BUFFER);
        accessor(accessors, indexAccessor, GltfDocument.UNSIGNED_INT, corners, "SCALAR");
        if (png != null || !mesh.materials().isEmpty()) {
            prim.put("material", 0);
            Material first = mesh.materials().isEmpty() ? null : mesh.materials().get(0);
            ObjectNode mat = root.putArray("materials").addObject().put("name", first != null ? first.name() : "skin");
            ObjectNode pbr = mat.putObject("pbrMetallicRoughness").put("metallicFactor", 0.0).put("roughnessFactor", 1.0);
            if (png != null) {
                pbr.putObject("baseColorTexture").put("index", 0);
                root.putArray("samplers").addObject().put("magFilter", 9729).put("minFilter", 9987).put("wrapS", 33071).put("wrapT", 33071);
                root.putArray("textures").addObject().put("sampler", 0).put("source", 0);
                views.addObject().put("buffer", 0).put("byteOffset", offset).put("byteLength", png.length);
                root.putArray("images").addObject().put("bufferView", views.size() - 1).put("mimeType", "image/png");
            } else if (first.diffuseColor() != null) {
                double[] kd = first.diffuseColor();
                pbr.putArray("baseColorFactor").add(kd[0]).add(kd[1]).add(kd[2]).add(1.0);
            }
        }
        root.putArray("buffers").addObject().put("byteLength", binLength);
        return root.toString();
    }

    private static int view(ArrayNode views, int offset, int length, int target) {
        views.addObject().put("buffer", 0).put("byteOffset", offset).put("byteLength", length).put("target", target);
        return offset + length;
    }

    private static ObjectNode accessor(ArrayNode accessors, int view, int componentType, int count, String type) {
        return accessors.addObject().put("bufferView", view).put("componentType", componentType).put("count", count).put("type", type);
    }

    /** Area-weighted vertex normals (#V by 3), for meshes that carry none. */
    static double[] vertexNormals(Mesh mesh) {
        double[] p = mesh.positions(), n = new double[p.length];
        int[] t = mesh.triangles();
        for (int f = 0; f < t.length; f += 3) {
            int i = 3 * t[f], j = 3 * t[f + 1], k = 3 * t[f + 2];
            double ux = p[j] - p[i], uy = p[j + 1] - p[i + 1], uz = p[j + 2] - p[i + 2];
            double vx = p[k] - p[i], vy = p[k + 1] - p[i + 1], vz = p[k + 2] - p[i + 2];
            double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
            for (int c : new int[] {i, j, k}) {
                n[c] += cx;
                n[c + 1] += cy;
                n[c + 2] += cz;
            }
        }
        return n;
    }
}
