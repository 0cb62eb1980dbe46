package org.facefit.mesh.io;

import org.facefit.files.AtomicFiles;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.facefit.mesh.Material;
import org.facefit.mesh.Mesh;

/**
 * Writes Wavefront OBJ (and its MTL library): positions (with {@code r g b} when the mesh has vertex
 * colours), texture coordinates, normals, {@code g}/{@code usemtl} runs from the mesh's groups, faces
 * {@code f v/vt/vn}. Numbers are written with {@link Double#toString(double)}, which reads back to the
 * identical double. Both files are written atomically ({@link AtomicFiles}).
 *
 * <p>An MTL file ({@code <name>.mtl} next to the OBJ file) is written when a texture file name is given
 * or the mesh has materials. With a texture file name, every material gets it as {@code map_Kd} (FaceFit
 * maps one photo); a mesh without materials then gets one material, {@value #DEFAULT_MATERIAL}.
 */
public final class ObjWriter {
    /** The material given to a textured mesh that has none. */
    public static final String DEFAULT_MATERIAL = "facefit_texture";

    private ObjWriter() {
    }

    /** Writes the OBJ (and an MTL only if the mesh has materials). */
    public static void write(Mesh mesh, Path objFile) throws IOException {
        write(mesh, objFile, null);
    }

    /**
     * Writes {@code objFile} and, if needed, {@code objFile} with extension {@code .mtl}, whose
     * materials refer to {@code textureFileName} (as written, typically a name relative to the OBJ
     * folder; may be null).
     */
    public static void write(Mesh mesh, Path objFile, String textureFileName) throws IOException {
        FiniteValues.require(mesh, objFile.toString());
        List<Material> materials = materials(mesh, textureFileName);
        String mtlName = null;
        if (!materials.isEmpty()) {
            String base = objFile.getFileName().toString();
            int dot = base.lastIndexOf('.');
            mtlName = (dot > 0 ? base.substring(0, dot) : base) + ".mtl";
            Path mtl = objFile.toAbsolutePath().resolveSibling(mtlName);
            AtomicFiles.write(mtl, out -> writeMtl(materials, out));
        }
        String lib = mtlName;
        String forceMaterial = textureFileName != null && mesh.materials().isEmpty() && noGroupMaterial(mesh) ? DEFAULT_MATERIAL : null;
        AtomicFiles.write(objFile, out -> writeObj(mesh, out, lib, forceMaterial));
    }

    private static boolean noGroupMaterial(Mesh mesh) {
        for (Mesh.Group g : mesh.groups()) if (g.material() != null) return false;
        return true;
    }

    private static List<Material> materials(Mesh mesh, String texture) {
        Map<String, Material> byName = new LinkedHashMap<>();
        for (Material m : mesh.materials()) byName.putIfAbsent(m.name(), m);
        for (Mesh.Group g : mesh.groups()) {
            if (g.material() != null) byName.putIfAbsent(g.material(), Material.named(g.material()));
        }
        if (texture != null && byName.isEmpty()) byName.put(DEFAULT_MATERIAL, new Material(DEFAULT_MATERIAL, new double[] {1, 1, 1}, texture));
        List<Material> out = new ArrayList<>();
        for (Material m : byName.values()) {
            out.add(texture == null ? m : new Material(m.name(), m.diffuseColor(), texture));
        }
        return out;
    }

    /** Writes an MTL library (not closing the stream). */
    public static void writeMtl(List<Material> materials, OutputStream out) throws IOException {
        Writer w = new BufferedWriter(new OutputStreamWriter(out, StandardCharsets.UTF_8));
        w.write("# written by FaceFit\n");
        for (Material m : materials) {
            w.write("\nnewmtl " + m.name() + "\n");
            double[] kd = m.diffuseColor();
            w.write("Kd " + kd[0] + " " + kd[1] + " " + kd[2] + "\n");
            if (m.diffuseTexture() != null) w.write("map_Kd " + m.diffuseTexture() + "\n");
        }
        w.flush();
    }

    /**
     * Writes the OBJ text of {@code mesh} (not closing the stream); {@code mtlName} (or null) becomes
     * the {@code mtllib} line; {@code forceMaterial} (or null) is used for every group.
     */
    public static void writeObj(Mesh mesh, OutputStream out, String mtlName, String forceMaterial) throws IOException {
        Writer w = new BufferedWriter(new OutputStreamWriter(out, StandardCharsets.UTF_8), 1 << 16);
        StringBuilder sb = new StringBuilder(256);
        w.write("# written by FaceFit: " + mesh.vertexCount() + " vertices, " + mesh.triangleCount() + " triangles\n");
        if (mtlName != null) w.write("mtllib " + mtlName + "\n");
        double[] p = mesh.positions(), col = mesh.vertexColors();
        for (int i = 0; i < mesh.vertexCount(); i++) {
            sb.setLength(0);
            sb.append("v ").append(p[3 * i]).append(' ').append(p[3 * i + 1]).append(' ').append(p[3 * i + 2]);
            if (col != null) sb.append(' ').append(col[3 * i]).append(' ').append(col[3 * i + 1]).append(' ').append(col[3 * i + 2]);
            w.append(sb).append('\n');
        }
        double[] uv = mesh.texCoords();
        if (uv != null) {
            for (int i = 0; i < uv.length / 2; i++) {
                sb.setLength(0);
                sb.append("vt ").append(uv[2 * i]).append(' ').append(uv[2 * i + 1]).append('\n');
                w.append(sb);
            }
        }
        double[] n = mesh.normals();
        if (n != null) {
            for (int i = 0; i < n.length / 3; i++) {
                sb.setLength(0);
                sb.append("vn ").append(n[3 * i]).append(' ').append(n[3 * i + 1]).append(' ').append(n[3 * i + 2]).append('\n');
                w.append(sb);
            }
        }
        int[] tri = mesh.triangles(), tt = mesh.triangleTexCoords(), tn = mesh.triangleNormals(), tg = mesh.triangleGroups();
        int lastGroup = -1;
        String lastMaterial = null;
        for (int t = 0; t < mesh.triangleCount(); t++) {
            if (tg[t] != lastGroup) {
                lastGroup = tg[t];
                Mesh.Group g = mesh.groups().get(lastGroup);
                w.write("g " + g.name() + "\n");
                String mat = forceMaterial != null ? forceMaterial : g.material();
                // usemtl persists across g statements; a bare usemtl (read back as no material) ends it
                if (mat != null) w.write("usemtl " + mat + "\n");
                else if (lastMaterial != null) w.write("usemtl\n");
                lastMaterial = mat;
            }
            sb.setLength(0);
            sb.append('f');
            for (int c = 0; c < 3; c++) {
                int k = 3 * t + c;
                sb.append(' ').append(tri[k] + 1);
                if (tt != null || tn != null) {
                    sb.append('/');
                    if (tt != null) sb.append(tt[k] + 1);
                    if (tn != null) sb.append('/').append(tn[k] + 1);
                }
            }
            w.append(sb).append('\n');
        }
        w.flush();
    }
}
