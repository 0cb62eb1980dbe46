package org.facefit.ui.craft;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.craft.CraftOptions;
import org.facefit.craft.CraftSession;
import org.facefit.craft.PullMode;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.ReferenceModel;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import org.facefit.mesh.io.MeshReadResult;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The crafted face written as glb, ply and obj + mtl reads back with the crafted positions (and the texture when the UVs fit). */
class CraftExportTest {
    /** Text formats write shortest decimals, binary ones floats: positions agree to float precision (mesh units). */
    static final double TOL_POSITION = 1e-6;
    static Mesh crafted;
    @TempDir
    Path dir;

    @BeforeAll
    static void craft() {
        CraftSession s = new CraftSession(ReferenceModel.embedded(), null, null, CraftOptions.defaults());
        s.beginCurvePull(ContourCurve.NOSE, 4, PullMode.NONE);
        s.drag(0, 0.02, 0.03);
        s.endPull();
        crafted = s.mesh();
    }

    private static double maxDifference(Mesh a, Mesh b) {
        assertEquals(a.vertexCount(), b.vertexCount());
        double m = 0;
        for (int i = 0; i < a.positions().length; i++) m = Math.max(m, Math.abs(a.positions()[i] - b.positions()[i]));
        return m;
    }

    @Test
    void everyFormatReadsBackAsTheCraftedFace() throws IOException {
        for (String ext : new String[] {"glb", "ply", "obj"}) {
            Path f = dir.resolve("face." + ext);
            Path[] written = CraftExport.write(crafted, null, null, f);
            assertEquals(f, written[0]);
            MeshReadResult r = MeshIO.readAsStored(f);
            assertTrue(maxDifference(crafted, r.mesh()) < TOL_POSITION, ext + ": " + maxDifference(crafted, r.mesh()));
        }
        assertTrue(Files.readString(dir.resolve("face.mtl")).contains("newmtl " + CraftExport.SKIN_MATERIAL));
        assertTrue(Files.readString(dir.resolve("face.obj")).contains("mtllib face.mtl"));
    }

    @Test
    void aHeadWithTheFaceTrianglesTexturesTheExport() throws IOException {
        Mesh uv = crafted.copy();
        int n = uv.vertexCount();
        double[] t = new double[2 * n];
        for (int i = 0; i < n; i++) {
            t[2 * i] = (i % 97) / 97.0;
            t[2 * i + 1] = (i % 89) / 89.0;
        }
        uv.setTexCoords(t, null);
        BufferedImage img = new BufferedImage(8, 8, BufferedImage.TYPE_INT_RGB);
        Path[] glb = CraftExport.write(crafted, uv, img, dir.resolve("t.glb"));
        assertEquals(1, glb.length);
        MeshReadResult r = MeshIO.readAsStored(glb[0]);
        assertTrue(r.mesh().hasTexCoords() && r.texture() != null, "the glb carries the UVs and the texture");
        Path[] obj = CraftExport.write(crafted, uv, img, dir.resolve("t.obj"));
        assertEquals(3, obj.length, "obj, mtl and png");
        assertTrue(Files.readString(obj[1]).contains("map_Kd t.png"));
    }

    /** A saved painting (the project's paint section) textures every format with its own pixels and UVs. */
    @Test
    void theProjectsPaintingTexturesTheExportPixelForPixel() throws IOException {
        Mesh ref = ReferenceModel.embedded().mesh();
        int n = ref.vertexCount();
        double[] uv = new double[2 * n];
        for (int i = 0; i < n; i++) {
            uv[2 * i] = (i % 101) / 101.0;
            uv[2 * i + 1] = (i % 83) / 83.0;
        }
        boofcv.struct.image.InterleavedU8 tex = new boofcv.struct.image.InterleavedU8(64, 32, 4);
        java.util.Random r = new java.util.Random(3);
        for (int i = 0; i < tex.data.length; i++) tex.data[i] = (byte) (i % 4 == 3 ? 255 : r.nextInt(256));
        org.facefit.project.ProjectPainting p = new org.facefit.project.ProjectPainting("embedded:portrait", "crafted face", "test",
                java.util.Map.of(), crafted.positions().clone(), uv, ref.triangles().clone(), org.facefit.image.io.ImageFiles.pngBytes(tex));
        Mesh painted = org.facefit.paint.job.SavedPaintings.mesh(p);
        BufferedImage img = org.facefit.image.io.ImageFiles.toBufferedImage(org.facefit.paint.job.SavedPaintings.texture(p));
        MeshReadResult glb = MeshIO.readAsStored(CraftExport.write(crafted, painted, img, dir.resolve("p.glb"))[0]);
        assertTrue(java.util.Arrays.equals(tex.data, glb.texture().data), "the glb's texture is the painting's");
        Path[] obj = CraftExport.write(crafted, painted, img, dir.resolve("p.obj"));
        assertTrue(java.util.Arrays.equals(tex.data, org.facefit.image.io.ImageFiles.read(obj[2]).data), "the obj's PNG is the painting's");
        Mesh back = MeshIO.readAsStored(obj[0]).mesh();
        double worst = 0;
        for (int t = 0; t < back.triangleTexCoords().length; t++) {
            int a = back.triangleTexCoords()[t], b = painted.triangleTexCoords()[t];
            worst = Math.max(worst, Math.abs(back.texCoords()[2 * a] - painted.texCoords()[2 * b]));
            worst = Math.max(worst, Math.abs(back.texCoords()[2 * a + 1] - painted.texCoords()[2 * b + 1]));
        }
        assertTrue(worst < TOL_POSITION, "UVs as painted: " + worst);
    }
}
