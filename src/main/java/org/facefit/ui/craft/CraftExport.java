package org.facefit.ui.craft;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.facefit.files.AtomicFiles;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Material;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import org.facefit.mesh.io.ObjWriter;

/**
 * Writes the crafted face by the target's extension, through the project's mesh writers
 * ({@link MeshIO}): {@code .glb} (glTF 2.0 binary, the texture embedded), {@code .ply} (binary, the
 * texture beside it as {@code NAME.png}) or {@code .obj} with its {@code .mtl} (and {@code NAME.png}).
 * The texture is the project's mapped photo when the project's head is the standard face's head (the
 * same triangles: its UVs fit the crafted face); otherwise the face is written with a plain skin
 * material. Stored normals are dropped (the face moved; readers recompute them). All writes atomic.
 */
final class CraftExport {
    /** The untextured face's material colour (linear RGB). */
    static final double[] SKIN = {0.85, 0.68, 0.58};
    static final String SKIN_MATERIAL = "facefit_skin";

    private CraftExport() {
    }

    /**
     * @param uvSource a mesh whose UVs to give the face when its triangles are the face's (else ignored), or null
     * @param texture  the image those UVs map, or null
     * @return the files written
     */
    static Path[] write(Mesh crafted, Mesh uvSource, BufferedImage texture, Path target) throws IOException {
        Mesh m = crafted.copy();
        m.setNormals(null, null);
        boolean textured = texture != null && uvSource != null && uvSource.hasTexCoords()
                && Arrays.equals(uvSource.triangles(), m.triangles());
        if (textured) m.setTexCoords(uvSource.texCoords().clone(), uvSource.triangleTexCoords().clone());
        String name = target.getFileName().toString();
        String ext = name.lastIndexOf('.') < 0 ? "" : name.substring(name.lastIndexOf('.') + 1).toLowerCase(Locale.ROOT);
        String base = name.lastIndexOf('.') < 0 ? name : name.substring(0, name.lastIndexOf('.'));
        Path dir = target.toAbsolutePath().getParent();
        Path png = dir.resolve(base + ".png");
        switch (ext) {
            case "glb" -> {
                MeshIO.writeGlb(m, textured ? ImageFiles.fromBufferedImage(texture) : null, target);
                return new Path[] {target};
            }
            case "ply" -> {
                MeshIO.write(m, target);
                if (!textured) return new Path[] {target};
                ImageFiles.writePng(ImageFiles.fromBufferedImage(texture), png);
                return new Path[] {target, png};
            }
            case "obj" -> {
                Path mtl = dir.resolve(base + ".mtl");
                if (textured) {
                    ImageFiles.writePng(ImageFiles.fromBufferedImage(texture), png);
                    MeshIO.writeObj(m, target, png.getFileName().toString());
                    return new Path[] {target, mtl, png};
                }
                AtomicFiles.write(mtl, out -> ObjWriter.writeMtl(List.of(new Material(SKIN_MATERIAL, SKIN.clone(), null)), out));
                AtomicFiles.write(target, out -> ObjWriter.writeObj(m, out, mtl.getFileName().toString(), SKIN_MATERIAL));
                return new Path[] {target, mtl};
            }
            default -> throw new IOException(target + ": unknown format (use .obj, .ply or .glb)");
        }
    }
}
