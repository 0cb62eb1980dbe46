package org.facefit.mesh.io;

import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Base64;
import java.util.Random;
import org.facefit.image.Rgba;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Damaged STL and glTF files (bytes overwritten, files cut short) are read or refused with an
 * {@link IOException} (a {@link MeshFormatException} when the content is wrong), never another
 * exception.
 */
class StlGltfFuzzTest {
    static final int MUTATIONS = 400;
    static final long SEED = 20261222L;

    @TempDir
    Path dir;

    private static Mesh tetra() {
        Mesh m = Mesh.builder(new double[] {1, 1, 1, -1, -1, 1, -1, 1, -1, 1, -1, -1}, new int[] {0, 1, 3, 0, 3, 2, 0, 2, 1, 1, 2, 3})
                .texCoords(new double[] {0, 0, 1, 0, 0, 1, 1, 1}, null).build();
        return m;
    }

    /** The .glb as one .gltf file: its JSON chunk with the binary chunk as a base64 data URI. */
    private static void toGltf(Path glb, Path gltf) throws IOException {
        ByteBuffer b = ByteBuffer.wrap(Files.readAllBytes(glb)).order(ByteOrder.LITTLE_ENDIAN);
        int jsonLength = b.getInt(12);
        String json = new String(b.array(), 20, jsonLength, StandardCharsets.UTF_8).strip();
        int binLength = b.getInt(20 + jsonLength);
        byte[] bin = Arrays.copyOfRange(b.array(), 28 + jsonLength, 28 + jsonLength + binLength);
        ObjectNode root = (ObjectNode) new ObjectMapper().readTree(json);
        ((ObjectNode) root.get("buffers").get(0)).put("uri", "data:application/octet-stream;base64," + Base64.getEncoder().encodeToString(bin));
        Files.writeString(gltf, root.toPrettyString());
    }

    private void fuzz(Path original, String ext) throws IOException {
        byte[] good = Files.readAllBytes(original);
        Random rnd = new Random(SEED);
        for (int i = 0; i < MUTATIONS; i++) {
            byte[] b = good.clone();
            if (i % 5 == 0) {
                b = Arrays.copyOf(b, rnd.nextInt(b.length));
            } else {
                for (int k = 1 + rnd.nextInt(4); k > 0; k--) b[rnd.nextInt(b.length)] = (byte) rnd.nextInt(256);
            }
            Path f = dir.resolve("m" + i + ext);
            Files.write(f, b);
            try {
                MeshIO.readWithWarnings(f);
            } catch (IOException expected) {
                // refused with a message
            } catch (RuntimeException e) {
                fail("mutation " + i + " of " + ext + ": " + e, e);
            }
            Files.delete(f);
        }
    }

    @Test
    void damagedGlbIsReadOrRefused() throws IOException {
        Path f = dir.resolve("t.glb");
        MeshIO.writeGlb(tetra(), Rgba.create(4, 4), f);
        fuzz(f, ".glb");
    }

    @Test
    void damagedGltfJsonIsReadOrRefused() throws IOException {
        Path glb = dir.resolve("t.glb");
        MeshIO.writeGlb(tetra(), null, glb);
        toGltf(glb, dir.resolve("t.gltf"));
        fuzz(dir.resolve("t.gltf"), ".gltf");
    }

    @Test
    void damagedStlIsReadOrRefused() throws IOException {
        Path f = dir.resolve("t.stl");
        MeshIO.write(tetra(), f);
        fuzz(f, ".stl");
        Path a = dir.resolve("a.stl");
        Files.writeString(a, "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
        fuzz(a, ".stl");
    }

    @Test
    void lyingAccessorCountIsRefusedBeforeAllocating() throws IOException {
        Path f = dir.resolve("liar.gltf");
        Files.writeString(f, "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": 0}}]}],"
                + " \"buffers\": [{\"byteLength\": 4, \"uri\": \"data:application/octet-stream;base64,AAAAAA==\"}],"
                + " \"bufferViews\": [{\"buffer\": 0, \"byteLength\": 4}],"
                + " \"accessors\": [{\"bufferView\": 0, \"componentType\": 5126, \"count\": 700000000, \"type\": \"VEC3\"}]}");
        MeshFormatException e = assertThrows(MeshFormatException.class, () -> MeshIO.read(f));
        assertTrue(e.problem().contains("do not fit in its buffer view of 4 bytes"), e.getMessage());
    }
}
