package org.facefit.mesh.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.facefit.mesh.Material;
import org.facefit.mesh.Mesh;

/** One {@link ObjReader} run: the state of the stream and the arrays being filled. */
final class ObjParser {
    private final ObjLexer lex;
    private final String name;
    private final Path mtlFolder;
    private final WarningList warnings;

    private final DoubleArray v = new DoubleArray(1 << 12), vt = new DoubleArray(1 << 12), vn = new DoubleArray(1 << 12);
    private final DoubleArray colors = new DoubleArray(16);
    private long coloredVertices;
    private final IntArray tri = new IntArray(1 << 12), triT = new IntArray(1 << 12), triN = new IntArray(1 << 12);
    private final IntArray triG = new IntArray(1 << 10), src = new IntArray(1 << 10);
    private long facesWithT, facesWithN;
    private int faceCount;
    // corner indices that point past the vt / vn lists: {count, first line}; the attribute is dropped
    private final long[] danglingT = new long[2], danglingN = new long[2];
    private String firstDanglingT, firstDanglingN;

    private final List<Mesh.Group> groups = new ArrayList<>();
    private final Map<Mesh.Group, Integer> groupIndex = new HashMap<>();
    private String groupName = "default";
    private String material;
    private int currentGroup = -1;
    private final List<String> mtllibs = new ArrayList<>();
    private final Map<String, long[]> skipped = new LinkedHashMap<>(); // keyword -> {count, first line}

    // the face being read
    private int[] fv = new int[16], ft = new int[16], fn = new int[16], corners = new int[48];
    private final Triangulator triangulator = new Triangulator();

    // token cursor within lex.buf
    private int pos, ts, te;

    ObjParser(InputStream in, String name, Path mtlFolder) throws IOException {
        this.lex = new ObjLexer(in, name);
        this.name = name;
        this.mtlFolder = mtlFolder;
        this.warnings = new WarningList(ObjReader.MAX_WARNINGS);
    }

    private MeshFormatException error(String problem) {
        return MeshFormatException.atLine(name, lex.line, problem);
    }

    private boolean token() {
        byte[] b = lex.buf;
        int n = lex.len;
        while (pos < n && ObjLexer.isSpace(b[pos])) pos++;
        if (pos >= n) return false;
        ts = pos;
        while (pos < n && !ObjLexer.isSpace(b[pos])) pos++;
        te = pos;
        return true;
    }

    private boolean keyword(String k) {
        if (te - ts != k.length()) return false;
        for (int i = 0; i < k.length(); i++) if (lex.buf[ts + i] != k.charAt(i)) return false;
        return true;
    }

    /** The rest of the statement after the keyword, trimmed, as UTF-8 text ("" if none). */
    private String rest() {
        int s = pos, e = lex.len;
        while (s < e && ObjLexer.isSpace(lex.buf[s])) s++;
        while (e > s && ObjLexer.isSpace(lex.buf[e - 1])) e--;
        return new String(lex.buf, s, e - s, StandardCharsets.UTF_8);
    }

    private double number(String keyword, int which) throws MeshFormatException {
        double d = AsciiNumbers.parseDouble(lex.buf, ts, te);
        if (Double.isFinite(d)) return d;
        String what = "'" + keyword + "' value " + which; // built only for the message
        if (Double.isNaN(d)) {
            if (AsciiNumbers.isNonFiniteWord(lex.buf, ts, te)) {
                throw error(what + " is not a finite number: '" + AsciiNumbers.show(lex.buf, ts, te) + "'");
            }
            throw error(what + " is not a number: '" + AsciiNumbers.show(lex.buf, ts, te) + "'");
        }
        if (Double.isInfinite(d)) throw error(what + " is not a finite number: '" + AsciiNumbers.show(lex.buf, ts, te) + "'");
        return d;
    }

    /** Reads up to {@code max} numbers into {@code out}; returns how many there were. */
    private int numbers(double[] out, int max, String keyword) throws MeshFormatException {
        int k = 0;
        while (token()) {
            if (k == max) throw error("'" + keyword + "' has more than " + max + " numbers");
            out[k] = number(keyword, k + 1);
            k++;
        }
        return k;
    }

    MeshReadResult parse() throws IOException {
        double[] nums = new double[8];
        while (lex.next()) {
            pos = 0;
            if (!token()) continue;
            if (keyword("v")) {
                int k = numbers(nums, 7, "v");
                if (k < 3) throw error("'v' needs 3 coordinates, got " + k);
                v.add(nums[0]);
                v.add(nums[1]);
                v.add(nums[2]);
                if (k >= 6) {
                    if (coloredVertices == v.size() / 3 - 1) {
                        colors.add(nums[3]);
                        colors.add(nums[4]);
                        colors.add(nums[5]);
                    }
                    coloredVertices++;
                }
                if (k == 5) throw error("'v' with 5 numbers is neither x y z w nor x y z r g b");
            } else if (keyword("vt")) {
                int k = numbers(nums, 3, "vt");
                if (k < 1) throw error("'vt' needs at least 1 coordinate");
                vt.add(nums[0]);
                vt.add(k >= 2 ? nums[1] : 0);
            } else if (keyword("vn")) {
                int k = numbers(nums, 3, "vn");
                if (k != 3) throw error("'vn' needs 3 coordinates, got " + k);
                vn.add(nums[0]);
                vn.add(nums[1]);
                vn.add(nums[2]);
            } else if (keyword("f")) {
                face();
            } else if (keyword("g") || keyword("o")) {
                String r = rest().replaceAll("\\s+", " ");
                groupName = r.isEmpty() ? "default" : r;
                currentGroup = -1;
            } else if (keyword("usemtl")) {
                String r = rest();
                material = r.isEmpty() ? null : r;
                currentGroup = -1;
            } else if (keyword("mtllib")) {
                String r = rest();
                if (!r.isEmpty()) mtllibs.add(r);
            } else if (keyword("s") || keyword("l") || keyword("p") || keyword("vp") || keyword("cstype")
                    || keyword("deg") || keyword("curv") || keyword("curv2") || keyword("surf") || keyword("parm")
                    || keyword("trim") || keyword("hole") || keyword("scrv") || keyword("sp") || keyword("end")
                    || keyword("bmat") || keyword("step") || keyword("con") || keyword("mg") || keyword("lod")
                    || keyword("usemap") || keyword("maplib") || keyword("bevel") || keyword("c_interp")
                    || keyword("d_interp") || keyword("shadow_obj") || keyword("trace_obj") || keyword("ctech")
                    || keyword("stech")) {
                // known statements that do not describe a polygon mesh (or, for s, do not matter to it)
                if (!keyword("s")) skip(true);
            } else {
                skip(false);
            }
        }
        return finish();
    }

    private void skip(boolean known) {
        String k = AsciiNumbers.show(lex.buf, ts, te) + (known ? "" : "?");
        long[] c = skipped.get(k);
        if (c == null) {
            if (skipped.size() >= 100) return;
            skipped.put(k, new long[] {1, lex.line});
        } else {
            c[0]++;
        }
    }

    private int index(String what, int count) throws MeshFormatException {
        long i = AsciiNumbers.parseLong(lex.buf, ts, te);
        if (i == AsciiNumbers.NOT_AN_INTEGER) {
            throw error("bad " + what + " index '" + AsciiNumbers.show(lex.buf, ts, te) + "'");
        }
        long resolved = i > 0 ? i - 1 : count + i;
        if (i == 0) throw error(what + " index 0 (OBJ indices start at 1)");
        if (resolved < 0 || resolved >= count) {
            throw error(what + " index " + AsciiNumbers.show(lex.buf, ts, te) + " is out of range (" + count + " defined so far)");
        }
        return (int) resolved;
    }

    /**
     * A texture-coordinate or normal index: out of range (or 0) is counted as dangling and
     * returns -1, since FaceFit can drop the attribute and keep the geometry.
     */
    private int attributeIndex(String what, int count, long[] dangling, boolean normal) throws MeshFormatException {
        long i = AsciiNumbers.parseLong(lex.buf, ts, te);
        if (i == AsciiNumbers.NOT_AN_INTEGER) {
            throw error("bad " + what + " index '" + AsciiNumbers.show(lex.buf, ts, te) + "'");
        }
        long resolved = i > 0 ? i - 1 : count + i;
        if (i != 0 && resolved >= 0 && resolved < count) return (int) resolved;
        if (dangling[0]++ == 0) {
            dangling[1] = lex.line;
            String m = what + " index " + i
                    + (i == 0 ? " (OBJ indices start at 1)" : " is out of range (" + count + " defined so far)");
            if (normal) firstDanglingN = m;
            else firstDanglingT = m;
        }
        return -1;
    }

    private void face() throws IOException {
        int n = 0, form = -1;
        int vCount = v.size() / 3, tCount = vt.size() / 2, nCount = vn.size() / 3;
        while (token()) {
            if (n == fv.length) {
                fv = Arrays.copyOf(fv, 2 * n);
                ft = Arrays.copyOf(ft, 2 * n);
                fn = Arrays.copyOf(fn, 2 * n);
            }
            int cornerEnd = te;
            int s1 = -1, s2 = -1;
            for (int i = ts; i < cornerEnd; i++) {
                if (lex.buf[i] == '/') {
                    if (s1 < 0) s1 = i;
                    else if (s2 < 0) s2 = i;
                    else throw error("face corner '" + AsciiNumbers.show(lex.buf, ts, cornerEnd) + "' has more than two '/'");
                }
            }
            int cornerStart = ts;
            boolean hasT = false, hasN = false;
            te = s1 >= 0 ? s1 : cornerEnd;
            if (te == ts) throw error("face corner '" + AsciiNumbers.show(lex.buf, cornerStart, cornerEnd) + "' has no vertex index");
            fv[n] = index("vertex", vCount);
            ft[n] = -1;
            fn[n] = -1;
            if (s1 >= 0) {
                ts = s1 + 1;
                te = s2 >= 0 ? s2 : cornerEnd;
                if (te > ts) {
                    ft[n] = attributeIndex("texture coordinate", tCount, danglingT, false);
                    hasT = true;
                } else if (s2 < 0) {
                    throw error("face corner '" + AsciiNumbers.show(lex.buf, cornerStart, cornerEnd) + "' ends with '/'");
                }
                if (s2 >= 0) {
                    ts = s2 + 1;
                    te = cornerEnd;
                    if (te == ts) throw error("face corner '" + AsciiNumbers.show(lex.buf, cornerStart, cornerEnd) + "' ends with '/'");
                    fn[n] = attributeIndex("normal", nCount, danglingN, true);
                    hasN = true;
                }
            }
            int f = (hasT ? 1 : 0) | (hasN ? 2 : 0);
            if (form < 0) {
                form = f;
            } else if (form != f) {
                throw error("face corner " + (n + 1) + " '" + AsciiNumbers.show(lex.buf, cornerStart, cornerEnd)
                        + "' has a different form (v, v/vt, v//vn, v/vt/vn) than the first corner");
            }
            n++;
        }
        if (n < 3) throw error("a face needs at least 3 vertices, got " + n);
        if (currentGroup < 0) {
            Mesh.Group g = new Mesh.Group(groupName, material);
            Integer known = groupIndex.get(g);
            if (known == null) {
                known = groups.size();
                groups.add(g);
                groupIndex.put(g, known);
            }
            currentGroup = known;
        }
        boolean hasT = (form & 1) != 0, hasN = (form & 2) != 0;
        if (hasT) facesWithT++;
        if (hasN) facesWithN++;
        // corner indices are kept only while every face so far has them (else they are dropped at the end)
        boolean addT = hasT && facesWithT == faceCount + 1, addN = hasN && facesWithN == faceCount + 1;
        int t;
        if (n == 3) {
            corners[0] = 0;
            corners[1] = 1;
            corners[2] = 2;
            t = 1;
        } else {
            if (corners.length < 3 * n) corners = new int[3 * n];
            t = triangulator.triangulate(v.raw(), fv, n, corners);
        }
        for (int k = 0; k < 3 * t; k++) {
            int c = corners[k];
            tri.add(fv[c]);
            if (addT) triT.add(ft[c]);
            if (addN) triN.add(fn[c]);
        }
        for (int k = 0; k < t; k++) {
            triG.add(currentGroup);
            src.add(faceCount);
        }
        faceCount++;
    }

    private MeshReadResult finish() throws IOException {
        int vCount = v.size() / 3;
        if (faceCount == 0 && vCount == 0) throw MeshFormatException.inFile(name, "no geometry: no 'v' and no 'f' statement");
        if (faceCount == 0) warnings.add(name + ": no faces: " + vCount + " vertices only (a point cloud, not a surface)");
        if (lex.encodingNote() != null) warnings.add(name + ", line 1: " + lex.encodingNote());
        if (danglingT[0] > 0) {
            warnings.add(name + ", line " + danglingT[1] + ": " + firstDanglingT + " (" + danglingT[0]
                    + " corners in all); texture coordinates dropped, geometry kept");
            facesWithT = 0;
        }
        if (danglingN[0] > 0) {
            warnings.add(name + ", line " + danglingN[1] + ": " + firstDanglingN + " (" + danglingN[0]
                    + " corners in all); normals dropped, geometry kept");
            facesWithN = 0;
        }
        Mesh.Builder b = Mesh.builder(v.toArray(), tri.toArray());
        if (groups.isEmpty()) groups.add(new Mesh.Group("default", null));
        b.triangleGroups(triG.toArray(), groups).triangleSourceFaces(src.toArray());
        if (facesWithT > 0) {
            if (facesWithT == faceCount) {
                b.texCoords(vt.toArray(), triT.toArray());
            } else {
                warnings.add(name + ": " + (faceCount - facesWithT) + " of " + faceCount
                        + " faces have no texture coordinates; texture coordinates dropped");
            }
        }
        if (facesWithN > 0) {
            if (facesWithN == faceCount) {
                b.normals(vn.toArray(), triN.toArray());
            } else {
                warnings.add(name + ": " + (faceCount - facesWithN) + " of " + faceCount
                        + " faces have no normals; normals dropped");
            }
        }
        if (coloredVertices > 0) {
            if (coloredVertices == vCount) {
                b.vertexColors(colors.toArray());
            } else {
                warnings.add(name + ": " + (vCount - coloredVertices) + " of " + vCount
                        + " vertices have no colour; vertex colours dropped");
            }
        }
        for (Map.Entry<String, long[]> e : skipped.entrySet()) {
            String k = e.getKey();
            boolean unknown = k.endsWith("?");
            String word = unknown ? k.substring(0, k.length() - 1) : k;
            warnings.add(name + ", line " + e.getValue()[1] + ": " + (unknown ? "unknown" : "unsupported") + " statement '"
                    + word + "' skipped" + (e.getValue()[0] > 1 ? " (" + e.getValue()[0] + " times)" : ""));
        }
        b.materials(materials());
        return new MeshReadResult(b.build(), warnings.list());
    }

    private List<Material> materials() throws IOException {
        Map<String, Material> byName = new LinkedHashMap<>();
        if (mtlFolder != null) {
            for (String lib : mtllibs) {
                if (!MtlReader.staysInside(mtlFolder, lib)) {
                    warnings.add(name + ": material library '" + lib + "' lies outside the OBJ file's folder; not followed");
                    continue;
                }
                Path p = MtlReader.resolve(mtlFolder, lib);
                if (p == null) {
                    warnings.add(name + ": material library '" + lib + "' not found next to the OBJ file");
                    continue;
                }
                MtlReader.Result r;
                try {
                    r = MtlReader.readWithWarnings(p);
                } catch (MeshFormatException e) {
                    warnings.add(e.getMessage() + "; material library '" + lib + "' skipped, geometry kept");
                    continue;
                }
                warnings.addAll(r.warnings());
                for (Material m : r.materials()) byName.putIfAbsent(m.name(), m);
            }
        }
        for (Mesh.Group g : groups) {
            if (g.material() != null && !byName.containsKey(g.material())) {
                if (mtlFolder != null) {
                    warnings.add(name + ": material '" + g.material() + "' is used but not defined in a material library");
                }
                byName.put(g.material(), Material.named(g.material()));
            }
        }
        return new ArrayList<>(byName.values());
    }
}
