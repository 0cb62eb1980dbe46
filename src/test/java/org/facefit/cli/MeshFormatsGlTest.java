package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.SurfacePoint;
import org.facefit.data.EmbeddedData;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code render --mesh} and {@code map --project} on STL and binary glTF heads (OSMesa). */
@Tag("gl")
class MeshFormatsGlTest {
    @TempDir
    Path dir;

    private static InterleavedU8 photo() throws Exception {
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            return ImageFiles.read(in, EmbeddedData.PHOTO_PNG);
        }
    }

    @Test
    void rendersStlShadedAndGlbWithItsOwnTexture() throws Exception {
        Mesh head = EmbeddedData.genericHead();
        Path stl = dir.resolve("head.stl"), glb = dir.resolve("head.glb");
        MeshIO.write(head, stl);
        MeshIO.writeGlb(head, photo(), glb);
        for (Path mesh : new Path[] {stl, glb}) {
            Path out = dir.resolve(mesh.getFileName() + ".png");
            InfoCommandTest.Run r = InfoCommandTest.run("render", "--mesh", mesh.toString(), "--size", "96x96", "--out", out.toString());
            assertEquals(0, r.code(), r.err());
            assertTrue(r.out().contains(mesh == glb ? "textured" : "shaded"), r.out());
            InterleavedU8 img = ImageFiles.read(out);
            assertNotEquals(Rgba.get(img, 0, 0), Rgba.get(img, 48, 48), "the head is in the middle");
        }
    }

    /** A valid PLY named .obj is read by its content: the same render as the PLY under its own name. */
    @Test
    void aPlyNamedObjIsReadByContent() throws Exception {
        Path ply = dir.resolve("head.ply"), misnamed = dir.resolve("head-really-ply.obj");
        MeshIO.write(EmbeddedData.genericHead(), ply);
        Files.copy(ply, misnamed);
        InterleavedU8[] img = new InterleavedU8[2];
        Path[] meshes = {ply, misnamed};
        for (int i = 0; i < 2; i++) {
            Path out = dir.resolve("render-" + i + ".png");
            InfoCommandTest.Run r = InfoCommandTest.run("render", "--mesh", meshes[i].toString(), "--mode", "shaded", "--size", "96x96",
                    "--out", out.toString());
            assertEquals(0, r.code(), r.err());
            img[i] = ImageFiles.read(out);
        }
        assertNotEquals(Rgba.get(img[1], 0, 0), Rgba.get(img[1], 48, 48), "the head is in the middle");
        for (int y = 0; y < 96; y++) {
            for (int x = 0; x < 96; x++) assertEquals(Rgba.get(img[0], x, y), Rgba.get(img[1], x, y), "pixel " + x + "," + y);
        }
    }

    /**
     * The points of a project picked on {@code from}, moved to the same corners of {@code to}: STL
     * keeps the triangles but numbers the welded vertices in the order of their first corner.
     */
    private static void renumberPointsFor(Project p, Mesh from, Mesh to) {
        int[] map = new int[from.vertexCount()];
        for (int c = 0; c < from.triangles().length; c++) map[from.triangles()[c]] = to.triangles()[c];
        for (Correspondence c : p.correspondences().all()) {
            SurfacePoint s = c.mesh();
            int v = s.vertex() >= 0 ? map[s.vertex()] : s.vertex();
            p.correspondences().moveMeshPoint(c.id(), new SurfacePoint(v, s.triangle(), s.b0(), s.b1(), s.b2()));
        }
    }

    @Test
    void mapsProjectsWhoseMeshIsGlbOrStl() throws Exception {
        Mesh head = EmbeddedData.genericHead();
        MeshIO.writeGlb(head, null, dir.resolve("head.glb"));
        MeshIO.write(head, dir.resolve("head.stl"));
        for (String mesh : new String[] {"head.glb", "head.stl"}) {
            Project p = Project.defaultProject();
            p.setMeshSource(mesh);
            renumberPointsFor(p, head, MeshIO.read(dir.resolve(mesh)));
            Path project = dir.resolve(mesh + ".json");
            ProjectIO.write(p, project);
            Path out = dir.resolve("out-" + mesh);
            InfoCommandTest.Run r = InfoCommandTest.run("map", "--project", project.toString(), "--size", "64x64", "--no-templates",
                    "--out", out.toString());
            assertEquals(0, r.code(), mesh + ": " + r.err());
            JsonNode m = new ObjectMapper().readTree(out.resolve("metrics.json").toFile());
            double error = m.get("withoutTemplates").get("wholeHead").get("featureErrorMaxPx").asDouble();
            assertTrue(error < MapCommandGlTest.MAX_FEATURE_ERROR_PX, mesh + ": " + error);
            assertTrue(Files.size(out.resolve("head.obj")) > 0);
        }
    }

    /** The app may save a project whose texture is a GLB's embedded image; the command line maps it. */
    @Test
    void mapsAProjectWhoseTextureIsEmbeddedInAGlb() throws Exception {
        Mesh head = EmbeddedData.genericHead();
        InterleavedU8 photo = photo();
        MeshIO.writeGlb(head, photo, dir.resolve("textured.glb"));
        Project p = Project.defaultProject();
        p.setTextureSource("textured.glb");
        Path project = dir.resolve("glb-texture.json");
        ProjectIO.write(p, project);
        Path out = dir.resolve("out-glb-texture");
        InfoCommandTest.Run r = InfoCommandTest.run("map", "--project", project.toString(), "--size", "64x64", "--no-templates",
                "--out", out.toString());
        assertEquals(0, r.code(), r.err());
        InterleavedU8 written = ImageFiles.read(out.resolve("photo.png"));
        assertEquals(photo.width, written.width);
        assertEquals(photo.height, written.height);
        for (int y = 0; y < photo.height; y += 37) {
            for (int x = 0; x < photo.width; x += 41) {
                assertEquals(Rgba.get(photo, x, y), Rgba.get(written, x, y), "photo pixel " + x + "," + y);
            }
        }
    }

    @Test
    void aGlbWithoutTextureIsNamedAsSuch() throws Exception {
        MeshIO.writeGlb(EmbeddedData.genericHead(), null, dir.resolve("bare.glb"));
        Project p = Project.defaultProject();
        p.setTextureSource("bare.glb");
        Path project = dir.resolve("bare.json");
        ProjectIO.write(p, project);
        InfoCommandTest.Run r = InfoCommandTest.run("map", "--project", project.toString(), "--size", "64x64", "--no-templates",
                "--out", dir.resolve("out-bare").toString());
        assertNotEquals(0, r.code());
        assertTrue(r.err().contains("bare.glb") && r.err().contains("no embedded texture"), r.err());
    }
}
