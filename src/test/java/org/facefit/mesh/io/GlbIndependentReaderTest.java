package org.facefit.mesh.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import de.javagl.jgltf.model.AccessorFloatData;
import de.javagl.jgltf.model.AccessorIntData;
import de.javagl.jgltf.model.AccessorModel;
import de.javagl.jgltf.model.GltfModel;
import de.javagl.jgltf.model.MeshPrimitiveModel;
import de.javagl.jgltf.model.io.GltfModelReader;
import de.javagl.jgltf.model.io.GltfModelWriter;
import de.javagl.jgltf.model.v2.MaterialModelV2;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.data.EmbeddedData;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@link GlbWriter}'s output read by an independent glTF implementation (JglTF, de.javagl:jgltf-model,
 * test scope only), and a {@code .gltf} + {@code .bin} + {@code .png} written by JglTF read back by
 * {@link GltfReader}: neither side is only checked against itself.
 */
class GlbIndependentReaderTest {
    @TempDir
    Path dir;

    @Test
    void jgltfReadsTheWrittenHead() throws IOException {
        Mesh head = EmbeddedData.genericHead();
        InterleavedU8 tex = StlGltfRoundTripTest.checker();
        Path f = dir.resolve("head.glb");
        MeshIO.writeGlb(head, tex, f);
        GltfModel model = new GltfModelReader().read(f);
        assertEquals(1, model.getMeshModels().size());
        MeshPrimitiveModel prim = model.getMeshModels().get(0).getMeshPrimitiveModels().get(0);
        assertEquals(4, prim.getMode());
        AccessorModel pos = prim.getAttributes().get("POSITION"), uv = prim.getAttributes().get("TEXCOORD_0");
        assertNotNull(prim.getAttributes().get("NORMAL"));
        AccessorIntData idx = (AccessorIntData) prim.getIndices().getAccessorData();
        assertEquals(3 * head.triangleCount(), prim.getIndices().getCount());
        AccessorFloatData p = (AccessorFloatData) pos.getAccessorData(), t = (AccessorFloatData) uv.getAccessorData();
        for (int c = 0; c < 3 * head.triangleCount(); c++) {
            int g = idx.get(c), v = head.triangles()[c], ti = head.triangleTexCoords()[c];
            assertEquals(head.x(v), p.get(g, 0), StlGltfRoundTripTest.TOL_FLOAT32);
            assertEquals(head.y(v), p.get(g, 1), StlGltfRoundTripTest.TOL_FLOAT32);
            assertEquals(head.z(v), p.get(g, 2), StlGltfRoundTripTest.TOL_FLOAT32);
            assertEquals(head.texCoords()[2 * ti], t.get(g, 0), StlGltfRoundTripTest.TOL_UV);
            assertEquals(1 - head.texCoords()[2 * ti + 1], t.get(g, 1), StlGltfRoundTripTest.TOL_UV);
        }
        MaterialModelV2 mat = (MaterialModelV2) prim.getMaterialModel();
        ByteBuffer png = mat.getBaseColorTexture().getImageModel().getImageData();
        byte[] bytes = new byte[png.remaining()];
        png.get(bytes);
        assertArrayEquals(Rgba.toArgb(tex), Rgba.toArgb(ImageFiles.read(new ByteArrayInputStream(bytes), "jgltf image")));
    }

    @Test
    void gltfWithBinAndImageFilesWrittenByJgltfIsRead() throws IOException {
        Mesh head = EmbeddedData.genericHead();
        InterleavedU8 tex = StlGltfRoundTripTest.checker();
        Path glb = dir.resolve("head.glb");
        MeshIO.writeGlb(head, tex, glb);
        Path gltf = dir.resolve("out").resolve("head.gltf");
        Files.createDirectories(gltf.getParent());
        new GltfModelWriter().write(new GltfModelReader().read(glb), gltf.toFile());
        assertTrue(Files.list(gltf.getParent()).anyMatch(q -> q.toString().endsWith(".bin")), "external buffer written");
        MeshReadResult r = MeshIO.readWithWarnings(gltf);
        assertEquals(MeshIO.Format.GLTF, MeshIO.sniff(gltf));
        assertEquals(head.vertexCount(), r.mesh().vertexCount());
        assertArrayEquals(head.triangles(), r.mesh().triangles());
        assertNotNull(r.texture(), "texture read from the image file");
        assertArrayEquals(Rgba.toArgb(tex), Rgba.toArgb(r.texture()));
    }
}
