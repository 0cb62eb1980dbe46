package org.facefit.mesh.io;

import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.channels.ReadableByteChannel;
import java.util.ArrayList;
import java.util.List;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.PlyReader.Element;
import org.facefit.mesh.io.PlyReader.Property;

import static org.facefit.mesh.io.PlyReader.MAX_FACE_CORNERS;
import static org.facefit.mesh.io.PlyReader.MAX_LIST;

/**
 * The state of one {@link PlyReader} run: the header, then the elements in order (vertices, faces,
 * everything else skipped), ascii or binary, into the arrays of the {@link MeshReadResult}.
 */
final class PlyParser {
    private static final int ROLE_NONE = -1, X = 0, Y = 1, Z = 2, NX = 3, NY = 4, NZ = 5, U = 6, V = 7, R = 8, G = 9, B = 10;
    private final ByteSource in;
    private final String name;
    private final List<String> warnings = new ArrayList<>();
    private int format; // 0 ascii, 1 LE, 2 BE
    private List<Element> elements;
    private PlyValues values;

    // results
    private int vertexCount = -1;
    private double[] pos, nrm, uv, col;
    private IntArray tri = new IntArray(1 << 12), src = new IntArray(1 << 10);
    private DoubleArray cornerUv = new DoubleArray(16);
    private boolean hasCornerUv;
    private int faceCount;
    private final IntArray deferred = new IntArray(16); // polygons read before the vertices
    private final DoubleArray deferredUv = new DoubleArray(16);
    private final Triangulator triangulator = new Triangulator();
    private int[] corners = new int[3 * MAX_FACE_CORNERS];
    private int[] poly = new int[64];
    private double[] polyUv = new double[128];

    private final long fileSize; // -1 for streams

    PlyParser(ReadableByteChannel ch, String name, long fileSize) {
        this.in = new ByteSource(ch);
        this.name = name;
        this.fileSize = fileSize;
    }

    /**
     * Capacity to reserve for {@code perInstance} values of each instance of {@code e}: exact when
     * the file size proves the declared count plausible (every instance takes at least a few bytes),
     * capped for streams, so a lying header cannot make us allocate gigabytes up front.
     */
    private int capacity(Element e, int perInstance) {
        long want = e.count * perInstance;
        if (fileSize < 0) return (int) Math.min(want, 3L << 20);
        return (int) Math.min(want, Integer.MAX_VALUE - 16L);
    }

    /** An error in the data: at the line (ascii) or the byte (binary). */
    private MeshFormatException dataError(long byteAt, String problem) {
        return values.dataError(byteAt, problem);
    }

    MeshReadResult parse() throws IOException {
        PlyHeader h = PlyHeader.read(in, name, warnings);
        format = h.format;
        elements = h.elements;
        h.checkCountsFitFile(fileSize);
        values = new PlyValues(in, name, format, h.line + 1);
        in.order(format == 2 ? ByteOrder.BIG_ENDIAN : ByteOrder.LITTLE_ENDIAN);
        for (Element e : elements) {
            switch (e.name) {
                case "vertex" -> vertices(e);
                case "face" -> faces(e);
                default -> {
                    if (e.count > 0) warnings.add(name + ", line " + e.line + ": element '" + e.name + "' (" + e.count + ") skipped");
                    // an element without properties occupies no bytes: nothing to skip (and no 2^40-step loop)
                    if (!e.properties.isEmpty()) for (long i = 0; i < e.count; i++) skipInstance(e);
                }
            }
        }
        if (format == 0) {
            if (values.nextToken()) warnings.add(name + ", line " + values.tokenLine() + ": data after the last element ignored");
        } else if (in.read() >= 0) {
            warnings.add(name + ", byte " + (in.position() - 1) + ": data after the last element ignored");
        }
        return finish();
    }

    private void skipInstance(Element e) throws IOException {
        for (Property p : e.properties) {
            if (p.isList()) {
                long at = in.position();
                long n = count(p, at);
                if (n > MAX_LIST) throw dataError(at, "list '" + p.name() + "' of " + n + " items is too long");
                if (format == 0) {
                    for (long k = 0; k < n; k++) values.value(p.type(), p.name());
                } else if (!in.skip(n * p.type().size)) {
                    throw dataError(in.position(), "file ends inside element '" + e.name + "'");
                }
            } else if (format == 0) {
                values.value(p.type(), p.name());
            } else if (!in.skip(p.type().size)) {
                throw dataError(in.position(), "file ends inside element '" + e.name + "'");
            }
        }
    }

    private long count(Property p, long at) throws IOException {
        double c = values.value(p.countType(), p.name()); // no string building per list: this runs per face
        if (c < 0) throw dataError(at, "negative list count " + (long) c + " for '" + p.name() + "'");
        return (long) c;
    }

    private static int role(String n) {
        return switch (n) {
            case "x" -> X;
            case "y" -> Y;
            case "z" -> Z;
            case "nx" -> NX;
            case "ny" -> NY;
            case "nz" -> NZ;
            case "s", "u", "texture_u", "texture_s" -> U;
            case "t", "v", "texture_v", "texture_t" -> V;
            case "red", "diffuse_red", "r" -> R;
            case "green", "diffuse_green", "g" -> G;
            case "blue", "diffuse_blue", "b" -> B;
            default -> ROLE_NONE;
        };
    }

    private void vertices(Element e) throws IOException {
        if (e.count > Integer.MAX_VALUE / 3) throw MeshFormatException.atLine(name, e.line, "too many vertices: " + e.count);
        int n = (int) e.count;
        int[] roles = new int[e.properties.size()];
        boolean[] have = new boolean[11];
        for (int i = 0; i < roles.length; i++) {
            Property p = e.properties.get(i);
            int r = p.isList() ? ROLE_NONE : role(p.name());
            if (r != ROLE_NONE && have[r]) r = ROLE_NONE; // a second alias (u and s) is ignored
            roles[i] = r;
            if (r != ROLE_NONE) have[r] = true;
        }
        if (!have[X] || !have[Y] || !have[Z]) throw MeshFormatException.atLine(name, e.line, "element 'vertex' lacks x, y or z");
        boolean hasN = have[NX] && have[NY] && have[NZ], hasUv = have[U] && have[V], hasC = have[R] && have[G] && have[B];
        // allocate from the declared count, but a lying header must not make us allocate gigabytes
        // before the data runs out: grow in steps
        DoubleArray p = new DoubleArray(capacity(e, 3));
        DoubleArray nn = hasN ? new DoubleArray(capacity(e, 3)) : null;
        DoubleArray tt = hasUv ? new DoubleArray(capacity(e, 2)) : null;
        DoubleArray cc = hasC ? new DoubleArray(capacity(e, 3)) : null;
        double[] val = new double[11];
        for (int i = 0; i < n; i++) {
            for (int k = 0; k < roles.length; k++) {
                Property prop = e.properties.get(k);
                if (prop.isList()) {
                    long at = in.position();
                    long m = count(prop, at);
                    if (m > MAX_LIST) throw dataError(at, "list '" + prop.name() + "' of " + m + " items is too long");
                    for (long j = 0; j < m; j++) values.value(prop.type(), prop.name());
                    continue;
                }
                long at = in.position();
                double d = values.value(prop.type(), prop.name());
                int r = roles[k];
                if (r == ROLE_NONE) continue;
                if (!Double.isFinite(d)) throw dataError(at, "vertex " + i + " property '" + prop.name() + "' is not a finite number (" + d + ")");
                if (r >= R) d = prop.type().integer ? d / prop.type().max() : d;
                val[r] = d;
            }
            p.add(val[X]);
            p.add(val[Y]);
            p.add(val[Z]);
            if (hasN) {
                nn.add(val[NX]);
                nn.add(val[NY]);
                nn.add(val[NZ]);
            }
            if (hasUv) {
                tt.add(val[U]);
                tt.add(val[V]);
            }
            if (hasC) {
                cc.add(val[R]);
                cc.add(val[G]);
                cc.add(val[B]);
            }
        }
        vertexCount = n;
        pos = p.toArray();
        nrm = hasN ? nn.toArray() : null;
        uv = hasUv ? tt.toArray() : null;
        col = hasC ? cc.toArray() : null;
        // polygons read before the vertices
        for (int i = 0, u = 0; i < deferred.size(); ) {
            int m = deferred.get(i++);
            for (int k = 0; k < m; k++) poly[k] = deferred.get(i++);
            if (hasCornerUv) for (int k = 0; k < 2 * m; k++) polyUv[k] = deferredUv.get(u++);
            emit(m);
        }
    }

    private void faces(Element e) throws IOException {
        if (e.count > Integer.MAX_VALUE / 3) throw MeshFormatException.atLine(name, e.line, "too many faces: " + e.count);
        int idxProp = -1, uvProp = -1;
        for (int i = 0; i < e.properties.size(); i++) {
            Property p = e.properties.get(i);
            if (p.isList() && (p.name().equals("vertex_indices") || p.name().equals("vertex_index")) && idxProp < 0) idxProp = i;
            if (p.isList() && p.name().equals("texcoord") && uvProp < 0) uvProp = i;
        }
        if (idxProp < 0) throw MeshFormatException.atLine(name, e.line, "element 'face' has no 'vertex_indices' list");
        hasCornerUv = uvProp >= 0;
        int n = (int) e.count;
        // exact for triangle meshes; polygons grow the arrays
        tri = new IntArray(capacity(e, 3));
        src = new IntArray(capacity(e, 1));
        if (hasCornerUv) cornerUv = new DoubleArray(capacity(e, 6));
        for (int f = 0; f < n; f++) {
            int m = 0;
            long uvCount = 0, uvAt = 0;
            for (int k = 0; k < e.properties.size(); k++) {
                Property prop = e.properties.get(k);
                long at = in.position();
                if (!prop.isList()) {
                    values.value(prop.type(), prop.name());
                    continue;
                }
                long c = count(prop, at);
                if (k == idxProp) {
                    if (c < 3) throw dataError(at, "face " + f + " has " + c + " vertices; a face needs at least 3");
                    if (c > MAX_FACE_CORNERS) throw dataError(at, "face " + f + " has " + c + " vertices, more than " + MAX_FACE_CORNERS);
                    m = (int) c;
                    if (poly.length < m) poly = new int[Math.max(m, 2 * poly.length)];
                    for (int j = 0; j < m; j++) {
                        long iat = in.position();
                        double d = values.value(prop.type(), prop.name());
                        if (d != Math.rint(d)) throw dataError(iat, "face " + f + " vertex index " + d + " is not an integer");
                        if (d < 0 || d >= (vertexCount >= 0 ? vertexCount : vertexCountDeclared())) {
                            throw dataError(iat, "face " + f + " vertex index " + (long) d + " is out of range (" + (vertexCount >= 0 ? vertexCount : vertexCountDeclared()) + " vertices)");
                        }
                        poly[j] = (int) d;
                    }
                } else if (k == uvProp) {
                    if (c > 2L * MAX_FACE_CORNERS) throw dataError(at, "face " + f + " texcoord list of " + c + " values is too long");
                    if (polyUv.length < c) polyUv = new double[(int) Math.max(c, 2L * polyUv.length)];
                    for (int j = 0; j < c; j++) {
                        long vat = in.position();
                        double d = values.value(prop.type(), prop.name());
                        if (!Double.isFinite(d)) throw dataError(vat, "face " + f + " texcoord is not a finite number");
                        polyUv[j] = d;
                    }
                    uvCount = c;
                    uvAt = at;
                } else {
                    if (c > MAX_LIST) throw dataError(at, "list '" + prop.name() + "' of " + c + " items is too long");
                    for (long j = 0; j < c; j++) values.value(prop.type(), prop.name());
                }
            }
            if (hasCornerUv && uvCount != 2L * m) {
                throw dataError(uvAt, "face " + f + " texcoord list has " + uvCount + " values, expected 2 per corner (" + 2 * m + ")");
            }
            if (vertexCount >= 0) {
                emit(m);
            } else {
                deferred.add(m);
                for (int k = 0; k < m; k++) deferred.add(poly[k]);
                if (hasCornerUv) for (int k = 0; k < 2 * m; k++) deferredUv.add(polyUv[k]);
            }
        }
    }

    private long vertexCountDeclared() {
        for (Element e : elements) if (e.name.equals("vertex")) return e.count;
        return 0;
    }

    private void emit(int m) {
        int t = triangulator.triangulate(pos, poly, m, corners);
        for (int k = 0; k < 3 * t; k++) {
            int c = corners[k];
            tri.add(poly[c]);
            if (hasCornerUv) {
                cornerUv.add(polyUv[2 * c]);
                cornerUv.add(polyUv[2 * c + 1]);
            }
        }
        for (int k = 0; k < t; k++) src.add(faceCount);
        faceCount++;
    }

    private MeshReadResult finish() throws MeshFormatException {
        if (vertexCount < 0) {
            if (!elements.isEmpty() && faceCount > 0) throw MeshFormatException.inFile(name, "faces but no 'vertex' element");
            pos = new double[0];
            vertexCount = 0;
        }
        if (vertexCount == 0 && faceCount == 0) throw MeshFormatException.inFile(name, "no geometry: no vertex and no face");
        if (faceCount == 0) warnings.add(name + ": no faces: " + vertexCount + " vertices only (a point cloud, not a surface)");
        Mesh.Builder b = Mesh.builder(pos, tri.toArray()).triangleSourceFaces(src.toArray());
        if (hasCornerUv) {
            int[] c = new int[tri.size()];
            for (int i = 0; i < c.length; i++) c[i] = i;
            b.texCoords(cornerUv.toArray(), c);
            if (uv != null) warnings.add(name + ": both per-vertex and per-corner texture coordinates; the per-corner ones are used");
        } else if (uv != null) {
            b.texCoords(uv, null);
        }
        if (nrm != null) b.normals(nrm, null);
        if (col != null) b.vertexColors(col);
        return new MeshReadResult(b.build(), warnings);
    }
}
