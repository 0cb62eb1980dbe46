package org.facefit.tools;

import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.facefit.mesh.io.ObjWriter;

/**
 * Writes the embedded head midpoint-subdivided 0..N times as {@code DIR/head-L.obj} (positions and
 * triangles only), the meshes {@code bench-flatten} runs FaceFit and libigl on.
 * Usage: {@code ExportHeads DIR [N]} (N default 3: 3k, 13k, 51k, 205k vertices).
 */
public final class ExportHeads {
    private ExportHeads() {}

    public static void main(String[] args) throws Exception {
        Path dir = Path.of(args[0]);
        int levels = args.length > 1 ? Integer.parseInt(args[1]) : 3;
        Files.createDirectories(dir);
        Mesh head = EmbeddedData.genericHead();
        for (int l = 0; l <= levels; l++) {
            Mesh m = Subdivision.midpoint(head, l);
            Path f = dir.resolve("head-" + l + ".obj");
            ObjWriter.write(Mesh.of(m.positions(), m.triangles()), f);
            System.out.println(f + " " + m.vertexCount() + " vertices");
        }
    }
}
