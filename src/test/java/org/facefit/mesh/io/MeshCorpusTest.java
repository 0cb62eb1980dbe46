package org.facefit.mesh.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.facefit.mesh.Material;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The corpus under src/test/resources/meshes: every good file loads with the counts its content
 * implies (counted by hand from the file), every bad one is rejected with a message naming the file,
 * the line or byte, and the problem.
 */
class MeshCorpusTest {
    /** Areas from the triangulation vs. the polygon's shoelace area: only rounding differs. */
    static final double TOL_AREA = 1e-9;
    /** Exact decimal values parsed from text. */
    static final double TOL_PARSE = 0.0;
    /** Colours quantized to 8 bits in PLY. */
    static final double TOL_COLOR = 0.5 / 255;

    @TempDir
    Path dir;

    static Path resource(String name) {
        try {
            return Path.of(MeshCorpusTest.class.getResource("/meshes/" + name).toURI());
        } catch (URISyntaxException | NullPointerException e) {
            throw new AssertionError("missing test resource " + name, e);
        }
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource({
        // file, vertices, triangles, has UVs, has normals, has colours
        "triangle.obj, 3, 1, false, false, false",
        "quad_convex.obj, 4, 2, false, false, false",
        "quad_concave.obj, 4, 2, false, false, false",
        "hexagon_l_shape.obj, 6, 4, false, false, false",
        "star_12.obj, 12, 10, false, false, false",
        "negative_indices.obj, 4, 2, false, false, false",
        "forms_v_vt.obj, 3, 1, true, false, false",
        "forms_v_vn.obj, 3, 1, false, true, false",
        "forms_v_vt_vn.obj, 4, 2, true, true, false",
        "bom_crlf.obj, 3, 1, false, false, false",
        "lone_cr.obj, 3, 1, false, false, false",
        "continuation.obj, 4, 2, false, false, false",
        "comments_blank.obj, 3, 1, false, false, false",
        "groups_materials.obj, 4, 3, false, false, false",
        "vertex_colors.obj, 3, 1, false, false, true",
        "vt3_and_w.obj, 3, 1, true, false, false",
        "mixed_uv_faces.obj, 4, 2, false, false, false",
        "unknown_statements.obj, 3, 1, false, false, false",
        "point_cloud.obj, 4, 0, false, false, false",
        "missing_mtl.obj, 3, 1, false, false, false",
        "tabs_exponents.obj, 3, 1, false, false, false",
        "cube_ascii.ply, 8, 12, false, false, false",
        "point_cloud_ascii.ply, 3, 0, false, false, false",
        "attributes_ascii.ply, 3, 1, true, true, true",
        "skipped_elements_ascii.ply, 3, 1, false, false, false",
        "crlf_ascii.ply, 3, 1, false, false, false",
        "faces_before_vertices_ascii.ply, 4, 2, false, false, false",
        "texcoord_list_ascii.ply, 4, 2, true, false, false",
        "float_indices_ascii.ply, 3, 1, false, false, false",
    })
    void goodFileLoads(String file, int vertices, int triangles, boolean uv, boolean normals, boolean colors) throws IOException {
        Mesh m = MeshIO.read(resource("good/" + file));
        assertEquals(vertices, m.vertexCount(), "vertices");
        assertEquals(triangles, m.triangleCount(), "triangles");
        assertEquals(uv, m.hasTexCoords(), "texture coordinates");
        assertEquals(normals, m.hasNormals(), "normals");
        assertEquals(colors, m.hasVertexColors(), "vertex colours");
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        // file | line | problem fragment
        "bad_number.obj | 3 | is not a number: 'x'",
        "nan.obj | 2 | not a finite number: 'nan'",
        "infinity.obj | 3 | not a finite number: '1e999'",
        "index_out_of_range.obj | 4 | vertex index 4 is out of range (3 defined so far)",
        "index_zero.obj | 4 | vertex index 0",
        "negative_out_of_range.obj | 4 | vertex index -4 is out of range",
        "face_two_vertices.obj | 5 | a face needs at least 3 vertices, got 2",
        "mixed_corner_forms.obj | 5 | has a different form",
        "too_many_slashes.obj | 4 | more than two '/'",
        "v_too_few.obj | 2 | 'v' needs 3 coordinates, got 2",
        "binary_garbage.obj | 2 | binary data (byte 0x00)",
        "bad_index_text.obj | 4 | bad vertex index 'three'",
        "not_ply.ply | 1 | not a PLY file",
        "unknown_format.ply | 2 | unknown format 'binary_middle_endian'",
        "missing_end_header.ply | 5 | file ends inside the header",
        "bad_type.ply | 4 | unknown type 'flot'",
        "index_out_of_range.ply | 13 | vertex index 3 is out of range (3 vertices)",
        "face_two_vertices.ply | 13 | has 2 vertices; a face needs at least 3",
        "truncated_ascii.ply | 3 | element 'vertex' declares 3 items, more than the remaining 12 bytes",
        "bad_value.ply | 11 | 'y' is not a number: 'zero'",
        "nan.ply | 12 | 'y' is not a finite number: 'NaN'",
        "no_xyz.ply | 3 | element 'vertex' lacks x, y or z",
        "fractional_index.ply | 13 | must be an integer, got '1.5'",
        "texcoord_count.ply | 14 | face 0 texcoord list has 2 values, expected 2 per corner (6)",
        "empty_binary_body.ply | 3 | element 'vertex' declares 1 items, more than the remaining 0 bytes",
    })
    void badFileIsRejectedWithFileLineAndProblem(String file, long line, String problem) {
        Path p = resource("bad/" + file);
        MeshFormatException e = assertThrows(MeshFormatException.class, () -> MeshIO.read(p));
        assertEquals(p.toString() + ", line " + line + ": ", e.getMessage().substring(0, e.getMessage().indexOf(": ") + 2), e.getMessage());
        assertTrue(e.problem().contains(problem), "expected '" + problem + "' in: " + e.getMessage());
        assertFalse(e.getMessage().contains("\n"), "one line");
    }

    // ---------------------------------------------------------------- geometry and attributes

    private static double signedAreaZ(Mesh m) {
        double a = 0;
        for (int t = 0; t < m.triangleCount(); t++) {
            double ta = triangleAreaZ(m, t);
            assertTrue(ta > 0, "triangle " + t + " keeps the polygon's counter-clockwise orientation");
            a += ta;
        }
        return a;
    }

    private static double triangleAreaZ(Mesh m, int t) {
        int a = m.vertex(t, 0), b = m.vertex(t, 1), c = m.vertex(t, 2);
        return 0.5 * ((m.x(b) - m.x(a)) * (m.y(c) - m.y(a)) - (m.y(b) - m.y(a)) * (m.x(c) - m.x(a)));
    }

    /** Shoelace area of the mesh's vertices taken in file order as one polygon. */
    private static double shoelace(Mesh m, int[] order) {
        double a = 0;
        for (int i = 0; i < order.length; i++) {
            int p = order[i], q = order[(i + 1) % order.length];
            a += m.x(p) * m.y(q) - m.x(q) * m.y(p);
        }
        return 0.5 * a;
    }

    @Test
    void concavePolygonsAreCutIntoTrianglesThatTileThem() throws IOException {
        Mesh dart = MeshIO.read(resource("good/quad_concave.obj"));
        assertEquals(1.0, signedAreaZ(dart), TOL_AREA, "dart area");
        Mesh l = MeshIO.read(resource("good/hexagon_l_shape.obj"));
        assertEquals(3.0, signedAreaZ(l), TOL_AREA, "L area");
        Mesh star = MeshIO.read(resource("good/star_12.obj"));
        int[] order = new int[12];
        for (int i = 0; i < 12; i++) order[i] = i;
        assertEquals(shoelace(star, order), signedAreaZ(star), TOL_AREA, "star area");
        for (int s : star.triangleSourceFaces()) assertEquals(0, s, "all triangles come from face 0");
    }

    @Test
    void negativeIndicesAreRelativeToTheVerticesSoFar() throws IOException {
        Mesh m = MeshIO.read(resource("good/negative_indices.obj"));
        assertArrayEquals(new int[] {0, 1, 2, 1, 3, 2}, m.triangles());
        assertArrayEquals(new int[] {0, 1}, m.triangleSourceFaces());
    }

    @Test
    void continuationJoinsLines() throws IOException {
        Mesh m = MeshIO.read(resource("good/continuation.obj"));
        assertEquals(1.0, m.x(1), TOL_PARSE);
        assertEquals(0.0, m.y(1), TOL_PARSE);
        assertArrayEquals(new int[] {0, 0}, m.triangleSourceFaces(), "the continued quad is one source face");
    }

    @Test
    void numbersWithExponentsAndSigns() throws IOException {
        Mesh m = MeshIO.read(resource("good/tabs_exponents.obj"));
        assertArrayEquals(new double[] {0.15, -2, 3, 0.5, 0, 0, 0, 10, 0}, m.positions(), TOL_PARSE);
    }

    @Test
    void groupsAndMaterialsFromObjAndMtl() throws IOException {
        Mesh m = MeshIO.read(resource("good/groups_materials.obj"));
        assertEquals(List.of(new Mesh.Group("skin", "Skin"), new Mesh.Group("eyes", "Eye Material")), m.groups());
        assertArrayEquals(new int[] {0, 1, 0}, m.triangleGroups());
        assertEquals(2, m.materials().size());
        Material skin = m.materials().get(0);
        assertEquals("Skin", skin.name());
        assertArrayEquals(new double[] {0.9, 0.7, 0.6}, skin.diffuseColor(), TOL_PARSE);
        assertEquals("my face texture.png", skin.diffuseTexture(), "options skipped, spaces kept");
        assertEquals("Eye Material", m.materials().get(1).name());
        assertEquals(null, m.materials().get(1).diffuseTexture());
    }

    @Test
    void warningsExplainWhatWasDropped() throws IOException {
        MeshReadResult mixed = MeshIO.readWithWarnings(resource("good/mixed_uv_faces.obj"));
        assertTrue(mixed.warnings().stream().anyMatch(w -> w.contains("1 of 2 faces have no texture coordinates")), mixed.warnings().toString());
        MeshReadResult unknown = MeshIO.readWithWarnings(resource("good/unknown_statements.obj"));
        assertTrue(unknown.warnings().stream().anyMatch(w -> w.contains("line 6: unknown statement 'foo' skipped (2 times)")), unknown.warnings().toString());
        assertTrue(unknown.warnings().stream().anyMatch(w -> w.contains("line 4: unsupported statement 'l'")), unknown.warnings().toString());
        MeshReadResult noMtl = MeshIO.readWithWarnings(resource("good/missing_mtl.obj"));
        assertTrue(noMtl.warnings().stream().anyMatch(w -> w.contains("'does_not_exist.mtl' not found")), noMtl.warnings().toString());
        assertEquals("Nowhere", noMtl.mesh().materials().get(0).name(), "an undefined material is kept by name");
    }

    @Test
    void objVertexColoursAndPlyAttributes() throws IOException {
        Mesh obj = MeshIO.read(resource("good/vertex_colors.obj"));
        assertArrayEquals(new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, obj.vertexColors(), TOL_PARSE);
        Mesh ply = MeshIO.read(resource("good/attributes_ascii.ply"));
        assertArrayEquals(new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, ply.vertexColors(), TOL_COLOR);
        assertArrayEquals(new double[] {0, 0, 1, 0, 0, 1}, ply.texCoords(), TOL_PARSE);
        assertArrayEquals(ply.triangles(), ply.triangleTexCoords(), "per-vertex UVs");
        assertArrayEquals(new double[] {0, 0, 1, 0, 0, 1, 0, 0, 1}, ply.normals(), TOL_PARSE);
    }

    @Test
    void plySkippedPropertiesDoNotShiftValues() throws IOException {
        MeshReadResult r = MeshIO.readWithWarnings(resource("good/skipped_elements_ascii.ply"));
        assertArrayEquals(new double[] {0, 0, 0, 1, 0, 0, 0, 1, 0}, r.mesh().positions(), TOL_PARSE);
        assertArrayEquals(new int[] {0, 1, 2}, r.mesh().triangles());
        assertEquals(2, r.warnings().size(), r.warnings().toString()); // material and edge elements
    }

    @Test
    void plyPerCornerTexcoordAndFacesBeforeVertices() throws IOException {
        Mesh m = MeshIO.read(resource("good/texcoord_list_ascii.ply"));
        assertArrayEquals(new double[] {0, 0, 1, 0, 1, 1, 0.5, 0.5, 1, 1, 0, 1}, m.texCoords(), TOL_PARSE);
        Mesh f = MeshIO.read(resource("good/faces_before_vertices_ascii.ply"));
        assertArrayEquals(new int[] {0, 1, 2, 0, 2, 3}, f.triangles());
    }

    // ---------------------------------------------------------------- binary PLY (test-side writer)

    private static final double[] SQUARE = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    private static final int[] SQUARE_T = {0, 1, 2, 0, 2, 3};

    @ParameterizedTest(name = "{0} {1} {2} {3}")
    @CsvSource({
        "true, float, uchar, int",
        "false, float, uchar, int",
        "true, double, ushort, uint",
        "false, float64, uint8, uint32",
        "true, float32, int8, int16",
        "false, short, uint16, uchar",
        "true, int, int32, float",
        "false, uchar, uint, double",
    })
    void binaryPlyWithAnyTypesAndByteOrder(boolean le, String posType, String countType, String indexType) throws IOException {
        Path f = dir.resolve("b.ply");
        Files.write(f, TestPly.binary(le, SQUARE, SQUARE_T, posType, countType, indexType));
        Mesh m = MeshIO.read(f);
        assertArrayEquals(SQUARE, m.positions(), TOL_PARSE);
        assertArrayEquals(SQUARE_T, m.triangles());
        assertEquals(1.0, m.vertexColors()[2], TOL_COLOR, "blue 255");
        assertEquals(3.0 / 255, m.vertexColors()[9], TOL_COLOR, "red of vertex 3");
    }

    @Test
    void truncatedBinaryPlyNamesTheByte() throws IOException {
        byte[] full = TestPly.binary(true, SQUARE, SQUARE_T, "float", "uchar", "int");
        int header = TestPly.header(true, 4, 2, "float", "uchar", "int").length();
        int faceStart = header + 4 * 15;
        int cut = faceStart + 1 + 4 + 2; // inside the second index of the first face
        Path f = dir.resolve("cut.ply");
        Files.write(f, java.util.Arrays.copyOf(full, cut));
        MeshFormatException e = assertThrows(MeshFormatException.class, () -> MeshIO.read(f));
        assertEquals(faceStart + 5, e.byteOffset(), e.getMessage());
        assertTrue(e.getMessage().startsWith(f + ", byte " + (faceStart + 5) + ": file ends"), e.getMessage());
    }

    @Test
    void binaryIndexOutOfRangeNamesTheByte() throws IOException {
        int[] bad = {0, 1, 2, 0, 2, 9};
        Path f = dir.resolve("range.ply");
        Files.write(f, TestPly.binary(false, SQUARE, bad, "float", "uchar", "int"));
        int header = TestPly.header(false, 4, 2, "float", "uchar", "int").length();
        long secondFace = header + 4 * 15 + (1 + 12 + 1);
        MeshFormatException e = assertThrows(MeshFormatException.class, () -> MeshIO.read(f));
        assertEquals(secondFace + 1 + 8, e.byteOffset(), e.getMessage());
        assertTrue(e.problem().contains("vertex index 9 is out of range (4 vertices)"), e.getMessage());
    }

    // ---------------------------------------------------------------- limits and sniffing

    @Test
    void enormousStatementIsRejectedNotBuffered() throws IOException {
        Path f = dir.resolve("long.obj");
        StringBuilder sb = new StringBuilder("v 0 0 0\nv 1 0 0\nv 0 1 0\nf");
        while (sb.length() < ObjLexer.MAX_STATEMENT + 100) sb.append(" 1 2 3");
        Files.writeString(f, sb.append('\n').toString());
        MeshFormatException e = assertThrows(MeshFormatException.class, () -> MeshIO.read(f));
        assertEquals(4, e.line());
        assertTrue(e.problem().contains("longer than 65536 bytes"), e.getMessage());
    }

    @Test
    void plyContentIsSniffedWhateverTheName() throws IOException {
        Path f = dir.resolve("actually_ply.obj");
        Files.copy(resource("good/cube_ascii.ply"), f);
        assertEquals(12, MeshIO.read(f).triangleCount());
    }

    @Test
    void unknownExtensionIsAClearError() throws IOException {
        Path f = dir.resolve("mesh.xyz");
        Files.writeString(f, "hello x\n");
        MeshFormatException e = assertThrows(MeshFormatException.class, () -> MeshIO.read(f));
        assertTrue(e.getMessage().startsWith(f + ": unknown mesh format '.xyz'"), e.getMessage());
    }

    @Test
    void streamApiKeepsMaterialsByName() throws IOException {
        try (var in = Files.newInputStream(resource("good/groups_materials.obj"))) {
            Mesh m = ObjReader.read(in, "stream");
            assertNotNull(m);
            assertEquals("Skin", m.materials().get(0).name());
            assertEquals(null, m.materials().get(0).diffuseTexture(), "no MTL lookup for streams");
        }
    }

    @Test
    void headerCountsBeyondTheFileSizeAreRejectedBeforeAllocating() throws IOException {
        Path f = dir.resolve("liar.ply");
        Files.writeString(f, "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
                + "property float y\nproperty float z\nend_header\n" + "abcdefghijkl");
        MeshFormatException e = assertThrows(MeshFormatException.class, () -> MeshIO.read(f));
        assertEquals(3, e.line());
        assertTrue(e.problem().contains("declares 2000000000 items, more than the remaining 12 bytes"), e.getMessage());
    }

    @Test
    void writtenFilesAreNotOwnerOnly() throws IOException {
        Path f = dir.resolve("perm.obj");
        MeshIO.write(Mesh.of(new double[] {0, 0, 0, 1, 0, 0, 0, 1, 0}, new int[] {0, 1, 2}), f);
        if (Files.getFileAttributeView(f, java.nio.file.attribute.PosixFileAttributeView.class) != null) {
            assertTrue(Files.getPosixFilePermissions(f).contains(java.nio.file.attribute.PosixFilePermission.OTHERS_READ),
                    "a new file gets rw-r--r--, not the temp file's rw-------");
        }
    }

    @Test
    void truncatedAsciiStreamFailsWhereTheDataEnds() throws IOException {
        try (var in = Files.newInputStream(resource("bad/truncated_ascii.ply"))) {
            MeshFormatException e = assertThrows(MeshFormatException.class, () -> PlyReader.read(in, "s.ply"));
            assertEquals("s.ply, line 12: file ends while reading 'x'", e.getMessage());
        }
    }
}
