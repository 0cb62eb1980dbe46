package org.facefit.mesh.io;

import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.Test;

/**
 * Seeded random garbage and mutations of valid files (byte flips, truncation, inserted and deleted
 * lines) thrown at both readers: every outcome must be a valid Mesh or an IOException (normally a
 * MeshFormatException), never another exception and never a hang.
 */
class MeshReaderFuzzTest {
    static final long SEED = 20261213L;
    static final int CASES_PER_SOURCE = 60;
    /** The whole run must finish in this time (a hang guard, not a performance assertion). */
    static final Duration HANG_GUARD = Duration.ofSeconds(20);

    private static final String[] GOOD = {
        "good/groups_materials.obj", "good/star_12.obj", "good/forms_v_vt_vn.obj", "good/continuation.obj",
        "good/cube_ascii.ply", "good/skipped_elements_ascii.ply", "good/attributes_ascii.ply", "good/texcoord_list_ascii.ply",
    };

    private static final String[] INSERTS = {
        "f 1 2 3", "f -1 -2 -3", "f 1/1/1 2/2/2 3/3/3", "v 1e308 1e308 1e308", "vt 0.5", "f 99999999999 1 2",
        "element vertex 4000000000", "property list uint uint vertex_indices", "3 0 0 0", "end_header", "\\",
        "v nan inf -inf", "g", "usemtl", "mtllib ../../../../etc/passwd", "f 1//", "f //1 2 3",
    };

    private int meshes, errors;

    private void feed(byte[] data, boolean ply) {
        try {
            Mesh m = ply ? PlyReader.read(new ByteArrayInputStream(data), "fuzz")
                         : ObjReader.readWithWarnings(new ByteArrayInputStream(data), "fuzz", null).mesh();
            assertTrue(m.vertexCount() >= 0);
            meshes++;
        } catch (MeshFormatException e) {
            assertTrue(e.getMessage().startsWith("fuzz"), e.getMessage());
            assertTrue(!e.getMessage().contains("\n"), "one-line message: " + e.getMessage());
            errors++;
        } catch (IOException e) {
            errors++;
        } catch (RuntimeException | StackOverflowError e) {
            throw new AssertionError("reader threw " + e + " for input: "
                    + new String(data, 0, Math.min(300, data.length), StandardCharsets.ISO_8859_1), e);
        }
    }

    private static byte[] mutate(byte[] src, Random r) {
        List<String> lines = new ArrayList<>(List.of(new String(src, StandardCharsets.ISO_8859_1).split("\n", -1)));
        byte[] out;
        switch (r.nextInt(5)) {
            case 0 -> { // byte flips
                out = src.clone();
                int k = 1 + r.nextInt(6);
                for (int i = 0; i < k && out.length > 0; i++) out[r.nextInt(out.length)] = (byte) r.nextInt(256);
                return out;
            }
            case 1 -> { // truncation
                return java.util.Arrays.copyOf(src, r.nextInt(src.length + 1));
            }
            case 2 -> { // inserted line
                lines.add(r.nextInt(lines.size() + 1), INSERTS[r.nextInt(INSERTS.length)]);
            }
            case 3 -> { // deleted or duplicated line
                int i = r.nextInt(lines.size());
                if (r.nextBoolean()) lines.remove(i);
                else lines.add(i, lines.get(i));
            }
            default -> { // digits changed
                out = src.clone();
                for (int i = 0; i < out.length; i++) {
                    if (out[i] >= '0' && out[i] <= '9' && r.nextInt(8) == 0) out[i] = (byte) ('0' + r.nextInt(10));
                    if (out[i] >= '0' && out[i] <= '9' && r.nextInt(40) == 0) out[i] = '-';
                }
                return out;
            }
        }
        return String.join("\n", lines).getBytes(StandardCharsets.ISO_8859_1);
    }

    @Test
    void mutatedAndRandomInputsGiveMeshesOrFormatErrors() {
        assertTimeoutPreemptively(HANG_GUARD, () -> {
            Random r = new Random(SEED);
            List<byte[]> sources = new ArrayList<>();
            List<Boolean> isPly = new ArrayList<>();
            for (String g : GOOD) {
                sources.add(Files.readAllBytes(MeshCorpusTest.resource(g)));
                isPly.add(g.endsWith(".ply"));
            }
            double[] sq = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
            int[] st = {0, 1, 2, 0, 2, 3};
            sources.add(TestPly.binary(true, sq, st, "float", "uchar", "int"));
            isPly.add(true);
            sources.add(TestPly.binary(false, sq, st, "double", "uint", "ushort"));
            isPly.add(true);
            for (int s = 0; s < sources.size(); s++) {
                for (int k = 0; k < CASES_PER_SOURCE; k++) {
                    byte[] m = mutate(sources.get(s), r);
                    if (r.nextInt(4) == 0) m = mutate(m, r);
                    feed(m, isPly.get(s));
                    feed(m, !isPly.get(s)); // and to the other reader
                }
            }
            for (int k = 0; k < 100; k++) { // pure garbage, sometimes after a valid-looking start
                byte[] g = new byte[r.nextInt(2000)];
                r.nextBytes(g);
                if (k % 3 == 0 && g.length > 10) System.arraycopy("ply\nformat".getBytes(StandardCharsets.US_ASCII), 0, g, 0, 10);
                feed(g, true);
                feed(g, false);
            }
        });
        assertTrue(meshes > 0 && errors > 0, "the mutations exercise both outcomes: " + meshes + " meshes, " + errors + " errors");
    }
}
