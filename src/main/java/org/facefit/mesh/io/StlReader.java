package org.facefit.mesh.io;

import org.facefit.files.InputFiles;
import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.facefit.mesh.Mesh;

/**
 * Reads STL, binary and ASCII, the usual output of 3D scanners and printers. STL stores every
 * triangle as three loose corners; {@link VertexWelder} joins corners at exactly the same position
 * into one vertex, so the mesh has its topology back (boundary loops, one-rings, mapping).
 *
 * <p>Which kind: a file whose size is exactly {@code 84 + 50 × count} (the count at byte 80) is
 * binary — even when its 80-byte header starts with "solid", as many exporters write — otherwise a
 * file starting with {@code solid} is ASCII. Facet normals and the binary attribute word are ignored
 * (FaceFit derives normals from the geometry). ASCII {@code solid … endsolid} blocks become groups;
 * a loop of more than three vertices is triangulated as a fan.
 *
 * <p>Errors ({@link MeshFormatException}): non-finite or non-numeric coordinates, a loop of fewer than
 * three vertices, a truncated binary file, no facet at all.
 */
public final class StlReader {
    static final int HEADER = 80;
    static final int FACET_BYTES = 50;

    private StlReader() {
    }

    /** True when {@code size} and the count word make this a binary STL. */
    static boolean isBinarySize(long size, long count) {
        return size >= HEADER + 4 && size == HEADER + 4 + FACET_BYTES * count;
    }

    public static MeshReadResult readWithWarnings(Path file) throws IOException {
        String name = MeshFormatException.name(file);
        try (FileChannel ch = InputFiles.openChannel(file)) {
            long size = ch.size();
            ByteSource in = new ByteSource(ch);
            in.order(ByteOrder.LITTLE_ENDIAN);
            if (in.ensure(HEADER + 4)) {
                in.skip(HEADER);
                long count = in.getInt() & 0xFFFFFFFFL;
                if (isBinarySize(size, count)) return binary(in, name, count);
            }
        }
        try (InputStream in = new BufferedInputStream(InputFiles.newInputStream(file), 1 << 16)) {
            return ascii(in, name);
        }
    }

    private static MeshReadResult binary(ByteSource in, String name, long count) throws IOException {
        if (count == 0) throw MeshFormatException.inFile(name, "no facets (binary STL with a count of 0)");
        if (count > Integer.MAX_VALUE / 3) throw MeshFormatException.atByte(name, HEADER, "too many facets: " + count);
        VertexWelder w = new VertexWelder((int) Math.min(count / 2 + 3, 1 << 24));
        int[] tri = new int[(int) (3 * count)];
        for (int f = 0; f < count; f++) {
            in.skip(12); // facet normal
            for (int c = 0; c < 3; c++) {
                long at = in.position();
                double x = in.getFloat(), y = in.getFloat(), z = in.getFloat();
                if (!Double.isFinite(x) || !Double.isFinite(y) || !Double.isFinite(z)) {
                    throw MeshFormatException.atByte(name, at, "facet " + f + " corner " + (c + 1) + " is not a finite point");
                }
                tri[3 * f + c] = w.add(x, y, z);
            }
            in.skip(2); // attribute byte count
        }
        return new MeshReadResult(Mesh.of(w.positions(), tri), List.of());
    }

    static MeshReadResult ascii(InputStream stream, String name) throws IOException {
        ObjLexer lex = new ObjLexer(stream, name);
        StatementCursor c = new StatementCursor(lex);
        VertexWelder w = new VertexWelder(1 << 12);
        IntArray tri = new IntArray(1 << 12), triG = new IntArray(1 << 10), src = new IntArray(1 << 10);
        List<Mesh.Group> groups = new ArrayList<>();
        List<String> warnings = new ArrayList<>();
        int[] loop = new int[16];
        int n = 0, facets = 0;
        boolean inLoop = false, first = true, warnedFan = false;
        double[] xyz = new double[3];
        while (lex.next()) {
            c.pos = 0;
            if (!c.token()) continue;
            if (first && !c.is("solid")) throw MeshFormatException.atLine(name, lex.line, "not an STL file: ASCII STL starts with 'solid'");
            first = false;
            if (c.is("solid")) {
                String s = c.rest();
                groups.add(new Mesh.Group(s.isEmpty() ? "solid " + (groups.size() + 1) : s, null));
            } else if (c.is("outer")) {
                inLoop = true;
                n = 0;
            } else if (c.is("vertex")) {
                if (!inLoop) throw MeshFormatException.atLine(name, lex.line, "'vertex' outside 'outer loop'");
                for (int k = 0; k < 3; k++) {
                    if (!c.token()) throw MeshFormatException.atLine(name, lex.line, "'vertex' needs 3 coordinates, got " + k);
                    xyz[k] = c.number(name, "'vertex' value " + (k + 1));
                }
                if (n == loop.length) loop = Arrays.copyOf(loop, 2 * n);
                loop[n++] = w.add(xyz[0], xyz[1], xyz[2]);
            } else if (c.is("endloop")) {
                if (n < 3) throw MeshFormatException.atLine(name, lex.line, "a facet needs at least 3 vertices, got " + n);
                if (n > 3 && !warnedFan) {
                    warnings.add(name + ", line " + lex.line + ": a facet of " + n + " vertices triangulated as a fan");
                    warnedFan = true;
                }
                for (int k = 1; k + 1 < n; k++) {
                    tri.add(loop[0]);
                    tri.add(loop[k]);
                    tri.add(loop[k + 1]);
                    triG.add(Math.max(0, groups.size() - 1));
                    src.add(facets);
                }
                facets++;
                inLoop = false;
            } else if (!(c.is("facet") || c.is("endfacet") || c.is("endsolid"))) {
                throw MeshFormatException.atLine(name, lex.line, "unknown STL keyword '" + c.text() + "'");
            }
        }
        if (first) throw MeshFormatException.inFile(name, "empty file");
        if (inLoop) throw MeshFormatException.atLine(name, lex.line, "file ends inside a facet");
        if (facets == 0) throw MeshFormatException.inFile(name, "no facets");
        if (groups.isEmpty()) groups.add(new Mesh.Group("default", null));
        Mesh m = Mesh.builder(w.positions(), tri.toArray()).triangleGroups(triG.toArray(), groups)
                .triangleSourceFaces(src.toArray()).build();
        return new MeshReadResult(m, warnings);
    }
}
