package org.facefit.mesh.io;

import boofcv.struct.image.InterleavedU8;
import com.fasterxml.jackson.databind.JsonNode;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Material;
import org.facefit.mesh.Mesh;
import org.joml.Matrix3d;
import org.joml.Matrix4d;
import org.joml.Vector3d;

/**
 * Reads glTF 2.0, {@code .gltf} (JSON with {@code .bin} files or data URIs) and {@code .glb}, into one
 * mesh: every triangle primitive of every mesh instance of the default scene (or of the first scene,
 * or of every root node when there is none), with its node's world transform applied to positions and
 * normals (a mirroring transform flips the winding back to counter-clockwise).
 *
 * <p>Kept: {@code POSITION} (required), {@code NORMAL} and {@code TEXCOORD_0} per corner (glTF's
 * {@code v} runs down the image, FaceFit's up: {@code v = 1 − v_glTF}); each primitive becomes a group,
 * each material a {@link Material} with its base-colour factor, and the first base-colour texture is
 * decoded with {@link ImageFiles} into {@link MeshReadResult#texture()} (an external image also stays
 * named in the material). glTF splits a vertex at every UV or normal seam; {@link VertexWelder} joins
 * the corners at one position again (exact), numbering vertices in glTF vertex order.
 *
 * <p>Warnings: point and line primitives skipped; texture coordinates or normals dropped when some
 * primitives lack them; an image that cannot be decoded. Errors ({@link MeshFormatException}): bad
 * JSON, indices or ranges outside their arrays, non-finite positions, no triangle at all.
 */
public final class GltfReader {
    private static final int TRIANGLES = 4, TRIANGLE_STRIP = 5, TRIANGLE_FAN = 6;

    private final GltfDocument doc;
    private final List<String> warnings = new ArrayList<>();
    private final VertexWelder welder = new VertexWelder(1 << 12);
    private final IntArray tri = new IntArray(1 << 12), cornerGltf = new IntArray(1 << 12), triG = new IntArray(1 << 10);
    private final DoubleArray uv = new DoubleArray(1 << 12), nrm = new DoubleArray(1 << 12);
    private final List<Mesh.Group> groups = new ArrayList<>();
    private final Map<Integer, Material> materials = new HashMap<>();
    private int gltfVertices, primitivesWithUv, primitivesWithNormals, primitives;
    private InterleavedU8 texture;

    private GltfReader(GltfDocument doc) {
        this.doc = doc;
    }

    public static MeshReadResult readWithWarnings(Path file) throws IOException {
        return new GltfReader(GltfDocument.read(file)).read();
    }

    private MeshReadResult read() throws IOException {
        for (int node : rootNodes()) node(node, new Matrix4d(), new HashSet<>());
        if (doc.array("nodes").isEmpty()) {
            for (int m = 0; m < doc.array("meshes").size(); m++) mesh(m, new Matrix4d());
        }
        if (tri.size() == 0) throw doc.error("no triangles: no mesh with a triangle primitive in the scene");
        Mesh.Builder b = Mesh.builder(welder.positions(), tri.toArray()).triangleGroups(triG.toArray(), groups);
        int[] corners = cornerGltf.toArray();
        if (primitivesWithUv == primitives) {
            b.texCoords(uv.toArray(), corners);
        } else if (primitivesWithUv > 0) {
            warnings.add(doc.name + ": " + (primitives - primitivesWithUv) + " of " + primitives
                    + " primitives have no TEXCOORD_0; texture coordinates dropped");
        }
        if (primitivesWithNormals == primitives) {
            b.normals(nrm.toArray(), corners.clone());
        } else if (primitivesWithNormals > 0) {
            warnings.add(doc.name + ": " + (primitives - primitivesWithNormals) + " of " + primitives
                    + " primitives have no NORMAL; normals dropped");
        }
        b.materials(new ArrayList<>(materials.values()));
        return new MeshReadResult(b.build(), warnings, texture);
    }

    private List<Integer> rootNodes() throws IOException {
        List<Integer> out = new ArrayList<>();
        JsonNode scenes = doc.array("scenes");
        if (!scenes.isEmpty()) {
            int s = doc.root.path("scene").asInt(0);
            for (JsonNode n : doc.get("scenes", s, "'scene'").path("nodes")) out.add(n.asInt(-1));
            return out;
        }
        Set<Integer> children = new HashSet<>();
        for (JsonNode n : doc.array("nodes")) for (JsonNode c : n.path("children")) children.add(c.asInt());
        for (int i = 0; i < doc.array("nodes").size(); i++) if (!children.contains(i)) out.add(i);
        return out;
    }

    private void node(int i, Matrix4d parent, Set<Integer> path) throws IOException {
        JsonNode n = doc.get("nodes", i, "a scene");
        if (!path.add(i)) throw doc.error("node " + i + " is its own ancestor (the node hierarchy has a cycle)");
        Matrix4d world = new Matrix4d(parent).mul(local(n, i));
        if (n.has("mesh")) mesh(n.path("mesh").asInt(-1), world);
        for (JsonNode c : n.path("children")) node(c.asInt(-1), world, path);
        path.remove(i);
    }

    private Matrix4d local(JsonNode n, int i) throws IOException {
        if (n.has("matrix")) {
            double[] m = numbers(n.path("matrix"), 16, "node " + i + " matrix");
            return new Matrix4d().set(m); // column-major, as glTF stores it
        }
        double[] t = n.has("translation") ? numbers(n.path("translation"), 3, "node " + i + " translation") : new double[3];
        double[] r = n.has("rotation") ? numbers(n.path("rotation"), 4, "node " + i + " rotation") : new double[] {0, 0, 0, 1};
        double[] s = n.has("scale") ? numbers(n.path("scale"), 3, "node " + i + " scale") : new double[] {1, 1, 1};
        return new Matrix4d().translationRotateScale(t[0], t[1], t[2], r[0], r[1], r[2], r[3], s[0], s[1], s[2]);
    }

    private double[] numbers(JsonNode a, int n, String what) throws MeshFormatException {
        if (!a.isArray() || a.size() != n) throw doc.error(what + " needs " + n + " numbers");
        double[] out = new double[n];
        for (int k = 0; k < n; k++) {
            if (!a.get(k).isNumber() || !Double.isFinite(a.get(k).asDouble())) {
                throw doc.error(what + " value " + (k + 1) + " is not a finite number");
            }
            out[k] = a.get(k).asDouble();
        }
        return out;
    }

    private void mesh(int m, Matrix4d world) throws IOException {
        JsonNode mesh = doc.get("meshes", m, "a node");
        JsonNode prims = mesh.path("primitives");
        for (int p = 0; p < prims.size(); p++) primitive(mesh, m, p, prims.get(p), world);
    }

    private void primitive(JsonNode mesh, int m, int p, JsonNode prim, Matrix4d world) throws IOException {
        String at = "mesh " + m + " primitive " + p;
        int mode = prim.path("mode").asInt(TRIANGLES);
        if (mode != TRIANGLES && mode != TRIANGLE_STRIP && mode != TRIANGLE_FAN) {
            warnings.add(doc.name + ": " + at + " has mode " + mode + " (points or lines), skipped");
            return;
        }
        JsonNode attrs = prim.path("attributes");
        if (!attrs.has("POSITION")) throw doc.error(at + " has no POSITION attribute");
        double[] pos = doc.floats(attrs.path("POSITION").asInt(-1), 3, at + " POSITION");
        int count = pos.length / 3;
        int[] idx = prim.has("indices") ? doc.indices(prim.path("indices").asInt(-1), at + " indices") : iota(count);
        for (int k = 0; k < idx.length; k++) {
            if (idx[k] >= count) throw doc.error(at + " index " + idx[k] + " is out of range (" + count + " vertices)");
        }
        int[] tris = triangles(idx, mode);
        if (tris.length == 0) return;
        boolean mirror = world.determinant3x3() < 0;
        int[] welded = new int[count];
        Vector3d v = new Vector3d();
        for (int k = 0; k < count; k++) {
            world.transformPosition(v.set(pos[3 * k], pos[3 * k + 1], pos[3 * k + 2]));
            if (!v.isFinite()) throw doc.error(at + " POSITION " + k + " is not a finite point");
            welded[k] = welder.add(v.x, v.y, v.z);
        }
        primitives++;
        if (attrs.has("TEXCOORD_0")) {
            double[] t = doc.floats(attrs.path("TEXCOORD_0").asInt(-1), 2, at + " TEXCOORD_0");
            if (t.length != 2 * count) throw doc.error(at + " TEXCOORD_0 has " + t.length / 2 + " elements, POSITION " + count);
            if (primitivesWithUv == primitives - 1) {
                for (int k = 0; k < count; k++) {
                    uv.add(t[2 * k]);
                    uv.add(1 - t[2 * k + 1]);
                }
            }
            primitivesWithUv++;
        }
        if (attrs.has("NORMAL")) {
            double[] n = doc.floats(attrs.path("NORMAL").asInt(-1), 3, at + " NORMAL");
            if (n.length != 3 * count) throw doc.error(at + " NORMAL has " + n.length / 3 + " elements, POSITION " + count);
            if (primitivesWithNormals == primitives - 1) {
                Matrix3d nm = new Matrix3d(world).invert().transpose();
                for (int k = 0; k < count; k++) {
                    nm.transform(v.set(n[3 * k], n[3 * k + 1], n[3 * k + 2]));
                    if (v.lengthSquared() > 0) v.normalize();
                    nrm.add(v.x);
                    nrm.add(v.y);
                    nrm.add(v.z);
                }
            }
            primitivesWithNormals++;
        }
        int group = groups.size();
        groups.add(new Mesh.Group(mesh.path("name").asText("mesh " + m) + (p > 0 ? " " + p : ""), material(prim, at)));
        for (int k = 0; k < tris.length; k += 3) {
            for (int c = 0; c < 3; c++) {
                int g = tris[k + (mirror ? 2 - c : c)];
                tri.add(welded[g]);
                cornerGltf.add(gltfVertices + g);
            }
            triG.add(group);
        }
        gltfVertices += count;
    }

    private static int[] iota(int n) {
        int[] a = new int[n];
        for (int i = 0; i < n; i++) a[i] = i;
        return a;
    }

    /** Triangle lists from the primitive's indices; strips alternate their winding, fans share the first index. */
    private static int[] triangles(int[] idx, int mode) {
        if (mode == TRIANGLES) return idx.length % 3 == 0 ? idx : Arrays.copyOf(idx, idx.length - idx.length % 3);
        int n = Math.max(0, idx.length - 2);
        int[] out = new int[3 * n];
        for (int i = 0; i < n; i++) {
            if (mode == TRIANGLE_FAN) {
                out[3 * i] = idx[0];
                out[3 * i + 1] = idx[i + 1];
                out[3 * i + 2] = idx[i + 2];
            } else {
                boolean odd = (i & 1) == 1;
                out[3 * i] = idx[i];
                out[3 * i + 1] = idx[odd ? i + 2 : i + 1];
                out[3 * i + 2] = idx[odd ? i + 1 : i + 2];
            }
        }
        return out;
    }

    /** The material's name (made on first use, with its base colour and texture), or null. */
    private String material(JsonNode prim, String at) throws IOException {
        if (!prim.has("material")) return null;
        int i = prim.path("material").asInt(-1);
        Material known = materials.get(i);
        if (known != null) return known.name();
        JsonNode mat = doc.get("materials", i, at);
        String name = mat.path("name").asText("");
        if (name.isEmpty()) name = "material " + i;
        JsonNode pbr = mat.path("pbrMetallicRoughness");
        double[] kd = null;
        if (pbr.path("baseColorFactor").isArray()) {
            double[] f = numbers(pbr.path("baseColorFactor"), 4, "material " + i + " baseColorFactor");
            kd = new double[] {f[0], f[1], f[2]};
        }
        String file = null;
        if (pbr.path("baseColorTexture").has("index")) {
            JsonNode tex = doc.get("textures", pbr.path("baseColorTexture").path("index").asInt(-1), "material " + i);
            if (tex.has("source")) {
                int image = tex.path("source").asInt(-1);
                JsonNode im = doc.get("images", image, "material " + i + " texture");
                if (im.has("uri") && !im.path("uri").asText().startsWith("data:")) file = im.path("uri").asText();
                if (texture == null) texture = decode(image);
            }
        }
        Material m = new Material(name, kd, file);
        materials.put(i, m);
        return name;
    }

    private InterleavedU8 decode(int image) throws IOException {
        JsonNode im = doc.array("images").get(image);
        if (im.has("uri") && !im.path("uri").asText().startsWith("data:")) {
            Path p = doc.relative(im.path("uri").asText(), "image " + image);
            if (!Files.isRegularFile(p)) {
                warnings.add(doc.name + ": image " + image + " '" + im.path("uri").asText() + "' not found next to the glTF file");
                return null;
            }
        }
        try {
            return ImageFiles.read(new ByteArrayInputStream(doc.imageBytes(image)), doc.name + " image " + image);
        } catch (IOException e) {
            warnings.add(e.getMessage() + "; the base-colour texture is not used");
            return null;
        }
    }
}
