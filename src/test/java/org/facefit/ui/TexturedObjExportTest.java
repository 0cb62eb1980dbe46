package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.*;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.ObjReader;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** File → Export's textured OBJ, read back with the project's own OBJ reader. */
class TexturedObjExportTest {
    /** Positions and UVs are written with 6 decimals. */
    static final double TOL_WRITTEN = 5e-7;

    @Test
    void theHeadRoundTripsWithItsUvsAndTexture(@TempDir Path dir) throws Exception {
        Mesh head = EmbeddedData.genericHead();
        BufferedImage tex = new BufferedImage(8, 4, BufferedImage.TYPE_INT_RGB);
        tex.setRGB(3, 1, 0x123456);
        Path[] files = TexturedObjExport.write(head, tex, dir.resolve("my head.obj"));
        assertEquals(3, files.length);
        for (Path f : files) assertTrue(Files.isRegularFile(f), f.toString());

        Mesh back = ObjReader.read(files[0]);
        assertEquals(head.vertexCount(), back.vertexCount());
        assertArrayEquals(head.triangles(), back.triangles());
        for (int i = 0; i < head.positions().length; i++) assertEquals(head.positions()[i], back.positions()[i], TOL_WRITTEN);
        for (int c = 0; c < head.triangles().length; c++) {
            for (int k = 0; k < 2; k++) {
                assertEquals(head.texCoords()[2 * head.triangleTexCoords()[c] + k], back.texCoords()[2 * back.triangleTexCoords()[c] + k], TOL_WRITTEN);
            }
        }
        assertEquals(files[2], FileReaders.materialTexture(back, files[0]).orElseThrow());
        BufferedImage png = ImageIO.read(files[2].toFile());
        assertEquals(0x123456, png.getRGB(3, 1) & 0xFFFFFF);
    }

    @Test
    void withoutATextureOnlyTheObjIsWritten(@TempDir Path dir) throws Exception {
        Mesh m = Mesh.of(new double[] {0, 0, 0, 1, 0, 0, 0, 1, 0}, new int[] {0, 1, 2});
        Path[] files = TexturedObjExport.write(m, null, dir.resolve("tri"));
        assertEquals(1, files.length);
        assertEquals(dir.resolve("tri.obj"), files[0]);
        assertEquals(1, ObjReader.read(files[0]).triangleCount());
    }
}
