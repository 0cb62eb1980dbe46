package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import de.javagl.jgltf.model.AccessorFloatData;
import de.javagl.jgltf.model.AccessorIntData;
import de.javagl.jgltf.model.GltfModel;
import de.javagl.jgltf.model.MeshPrimitiveModel;
import de.javagl.jgltf.model.io.GltfModelReader;
import de.javagl.jgltf.model.v2.MaterialModelV2;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

@Tag("gl")
class MapCommandGlTest {
    static final double MAX_FEATURE_ERROR_PX = 0.5;
    /** A render shows the head: at least this fraction of pixels differ from the top-left (background) pixel. */
    static final double MIN_HEAD_FRACTION = 0.05;

    @Test
    void mapsTheDefaultProjectEndToEnd(@TempDir Path dir) throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int code = Main.run(new String[] {"map", "--out", dir.toString(), "--size", "200x200"}, new PrintStream(out), new PrintStream(err));
        assertEquals(0, code, err.toString());
        for (String f : new String[] {"head.obj", "head.mtl", "head-templates.obj", "texture.png", "photo.png", "texture-templates.png", "uv.png", "uv-templates.png", "metrics.json"}) {
            assertTrue(Files.size(dir.resolve(f)) > 0, f);
        }
        JsonNode m = new ObjectMapper().readTree(dir.resolve("metrics.json").toFile());
        for (String k : new String[] {"withoutTemplates", "withTemplates"}) {
            JsonNode q = m.get(k).get("wholeHead");
            assertTrue(q.get("featureErrorMaxPx").asDouble() < MAX_FEATURE_ERROR_PX, k);
            assertEquals(0, q.get("degenerateTriangles").asInt(), k);
        }
        assertTrue(m.get("rendered").asBoolean());
        for (String v : new String[] {"front", "side", "three-quarter", "templates-front", "templates-side", "templates-three-quarter"}) {
            InterleavedU8 img = ImageFiles.read(dir.resolve(v + ".png"));
            int bg = Rgba.get(img, 0, 0), differ = 0;
            for (int y = 0; y < img.height; y++) for (int x = 0; x < img.width; x++) if (Rgba.get(img, x, y) != bg) differ++;
            assertTrue(differ > MIN_HEAD_FRACTION * img.width * img.height, v + ": " + differ + " head pixels");
        }
    }

    /** glTF stores float32; the head's coordinates are below 20 units. */
    static final double TOL_FLOAT32 = 1e-5;
    static final double TOL_UV = 1e-6;

    @Test
    void mapWritesGlbAndPlyBesideTheObj(@TempDir Path dir) throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int code = Main.run(new String[] {"map", "--out", dir.toString(), "--size", "64x64"}, new PrintStream(out), new PrintStream(err));
        assertEquals(0, code, err.toString());
        assertTrue(out.toString().contains("whole head:") && out.toString().contains("face region:"), out.toString());
        for (String stem : new String[] {"head", "head-templates"}) {
            Mesh obj = MeshIO.read(dir.resolve(stem + ".obj"));
            InterleavedU8 texture = ImageFiles.read(dir.resolve(stem.equals("head") ? "texture.png" : "texture-templates.png"));
            // the PLY, read back by the project's reader: same vertices, same UV at every corner
            Mesh ply = MeshIO.read(dir.resolve(stem + ".ply"));
            assertEquals(obj.vertexCount(), ply.vertexCount(), stem + ".ply vertices");
            assertEquals(obj.triangleCount(), ply.triangleCount(), stem + ".ply triangles");
            for (int c = 0; c < 3 * obj.triangleCount(); c++) {
                int a = obj.triangleTexCoords()[c], b = ply.triangleTexCoords()[c];
                assertEquals(obj.texCoords()[2 * a], ply.texCoords()[2 * b], TOL_UV, stem + ".ply u at corner " + c);
                assertEquals(obj.texCoords()[2 * a + 1], ply.texCoords()[2 * b + 1], TOL_UV, stem + ".ply v at corner " + c);
            }
            // the GLB, read by an independent glTF reader (JglTF): positions, UVs (v flipped) and the embedded texture
            GltfModel model = new GltfModelReader().read(dir.resolve(stem + ".glb"));
            MeshPrimitiveModel prim = model.getMeshModels().get(0).getMeshPrimitiveModels().get(0);
            AccessorFloatData p = (AccessorFloatData) prim.getAttributes().get("POSITION").getAccessorData();
            AccessorFloatData t = (AccessorFloatData) prim.getAttributes().get("TEXCOORD_0").getAccessorData();
            AccessorIntData idx = (AccessorIntData) prim.getIndices().getAccessorData();
            assertEquals(3 * obj.triangleCount(), prim.getIndices().getCount());
            assertTrue(p.getNumElements() >= obj.vertexCount(), stem + ".glb has every vertex");
            for (int c = 0; c < 3 * obj.triangleCount(); c++) {
                int g = idx.get(c), v = obj.triangles()[c], tc = obj.triangleTexCoords()[c];
                assertEquals(obj.x(v), p.get(g, 0), TOL_FLOAT32);
                assertEquals(obj.y(v), p.get(g, 1), TOL_FLOAT32);
                assertEquals(obj.z(v), p.get(g, 2), TOL_FLOAT32);
                assertEquals(obj.texCoords()[2 * tc], t.get(g, 0), TOL_UV);
                assertEquals(1 - obj.texCoords()[2 * tc + 1], t.get(g, 1), TOL_UV);
            }
            ByteBuffer png = ((MaterialModelV2) prim.getMaterialModel()).getBaseColorTexture().getImageModel().getImageData();
            byte[] bytes = new byte[png.remaining()];
            png.get(bytes);
            assertArrayEquals(Rgba.toArgb(texture), Rgba.toArgb(ImageFiles.read(new ByteArrayInputStream(bytes), stem + ".glb image")),
                    stem + ".glb embeds the rendering texture");
        }
    }

    @Test
    void mapOptionsReachMetrics(@TempDir Path dir) throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int code = Main.run(new String[] {"map", "--out", dir.toString(), "--size", "64x64", "--no-templates",
                "--parameterization", "shape-preserving", "--interpolate-contours", "false"}, new PrintStream(out), new PrintStream(err));
        assertEquals(0, code, err.toString());
        JsonNode m = new ObjectMapper().readTree(dir.resolve("metrics.json").toFile());
        assertEquals("shape-preserving", m.get("mapping").get("parameterization").asText());
        assertEquals(false, m.get("mapping").get("interpolateContours").asBoolean());
        // the lips' outline points: interior constraints of the default project
        assertEquals(org.facefit.project.Project.defaultProject().contour(org.facefit.correspond.FeatureContour.Name.MOUTH_OUTER)
                .orElseThrow().size(), m.get("interiorConstraints").asInt());
        assertTrue(m.get("withoutTemplates").get("wholeHead").get("featureErrorMaxPx").asDouble() < MAX_FEATURE_ERROR_PX);
    }
}
