package org.facefit.mesh.io;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.facefit.mesh.Mesh;

/**
 * Reads Wavefront OBJ: {@code v}, {@code vt}, {@code vn}, {@code f} (v, v/vt, v//vn, v/vt/vn, negative
 * indices), {@code g}, {@code usemtl}; polygons are fan-triangulated.
 *
 * <p>A first, simple version; the complete streaming reader (MTL, limits, every check) replaces it.
 */
public final class ObjReader {
    private ObjReader() {
    }

    public static Mesh read(Path file) throws IOException {
        try (InputStream in = Files.newInputStream(file)) {
            return read(in, MeshFormatException.name(file));
        }
    }

    public static Mesh read(InputStream in, String name) throws IOException {
        DoubleList v = new DoubleList(), vt = new DoubleList(), vn = new DoubleList();
        IntList tri = new IntList(), triT = new IntList(), triN = new IntList(), triG = new IntList(), src = new IntList();
        List<Mesh.Group> groups = new ArrayList<>();
        String group = "default";
        String material = null;
        int currentGroup = -1;
        boolean anyT = false, anyN = false, allT = true, allN = true;
        int faceIndex = 0;
        BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8));
        String line;
        long lineNo = 0;
        while ((line = r.readLine()) != null) {
            lineNo++;
            if (lineNo == 1 && line.startsWith("\uFEFF")) line = line.substring(1);
            int hash = line.indexOf('#');
            if (hash >= 0) line = line.substring(0, hash);
            line = line.strip();
            if (line.isEmpty()) continue;
            String[] tok = line.split("\\s+");
            try {
                switch (tok[0]) {
                    case "v" -> { need(tok, 4, name, lineNo); for (int i = 1; i <= 3; i++) v.add(num(tok[i], name, lineNo)); }
                    case "vt" -> { need(tok, 3, name, lineNo); vt.add(num(tok[1], name, lineNo)); vt.add(num(tok[2], name, lineNo)); }
                    case "vn" -> { need(tok, 4, name, lineNo); for (int i = 1; i <= 3; i++) vn.add(num(tok[i], name, lineNo)); }
                    case "g", "o" -> { group = tok.length > 1 ? line.substring(tok[0].length()).strip() : "default"; currentGroup = -1; }
                    case "usemtl" -> { material = tok.length > 1 ? tok[1] : null; currentGroup = -1; }
                    case "f" -> {
                        if (tok.length < 4) throw MeshFormatException.atLine(name, lineNo, "a face needs at least 3 vertices, got " + (tok.length - 1));
                        if (currentGroup < 0) {
                            groups.add(new Mesh.Group(group, material));
                            currentGroup = groups.size() - 1;
                        }
                        int n = tok.length - 1;
                        int[] fv = new int[n], ft = new int[n], fn = new int[n];
                        for (int i = 0; i < n; i++) {
                            String[] parts = tok[i + 1].split("/", -1);
                            fv[i] = index(parts[0], v.size / 3, "vertex", name, lineNo);
                            ft[i] = parts.length > 1 && !parts[1].isEmpty() ? index(parts[1], vt.size / 2, "texture coordinate", name, lineNo) : -1;
                            fn[i] = parts.length > 2 && !parts[2].isEmpty() ? index(parts[2], vn.size / 3, "normal", name, lineNo) : -1;
                        }
                        for (int i = 1; i + 1 < n; i++) {
                            int[] c = {0, i, i + 1};
                            for (int k : c) {
                                tri.add(fv[k]);
                                triT.add(ft[k]);
                                triN.add(fn[k]);
                                if (ft[k] >= 0) anyT = true; else allT = false;
                                if (fn[k] >= 0) anyN = true; else allN = false;
                            }
                            triG.add(currentGroup);
                            src.add(faceIndex);
                        }
                        faceIndex++;
                    }
                    default -> { /* s, mtllib, l, p and unknown statements are skipped */ }
                }
            } catch (NumberFormatException e) {
                throw MeshFormatException.atLine(name, lineNo, "not a number: " + e.getMessage());
            }
        }
        Mesh.Builder b = Mesh.builder(v.toArray(), tri.toArray());
        if (groups.isEmpty()) groups.add(new Mesh.Group("default", null));
        b.triangleGroups(triG.toArray(), groups).triangleSourceFaces(src.toArray());
        if (anyT && allT) b.texCoords(vt.toArray(), triT.toArray());
        if (anyN && allN) b.normals(vn.toArray(), triN.toArray());
        return b.build();
    }

    private static void need(String[] tok, int n, String name, long line) throws MeshFormatException {
        if (tok.length < n) throw MeshFormatException.atLine(name, line, "'" + tok[0] + "' needs " + (n - 1) + " numbers, got " + (tok.length - 1));
    }

    private static double num(String s, String name, long line) throws MeshFormatException {
        double d = Double.parseDouble(s);
        if (!Double.isFinite(d)) throw MeshFormatException.atLine(name, line, "not a finite number: " + s);
        return d;
    }

    private static int index(String s, int count, String what, String name, long line) throws MeshFormatException {
        int i;
        try {
            i = Integer.parseInt(s);
        } catch (NumberFormatException e) {
            throw MeshFormatException.atLine(name, line, "bad " + what + " index '" + s + "'");
        }
        int resolved = i > 0 ? i - 1 : count + i;
        if (i == 0 || resolved < 0 || resolved >= count) {
            throw MeshFormatException.atLine(name, line, what + " index " + i + " is out of range (" + count + " defined so far)");
        }
        return resolved;
    }

    static final class DoubleList {
        double[] a = new double[1024];
        int size;
        void add(double d) { if (size == a.length) a = java.util.Arrays.copyOf(a, a.length * 2); a[size++] = d; }
        double[] toArray() { return java.util.Arrays.copyOf(a, size); }
    }

    static final class IntList {
        int[] a = new int[1024];
        int size;
        void add(int d) { if (size == a.length) a = java.util.Arrays.copyOf(a, a.length * 2); a[size++] = d; }
        int[] toArray() { return java.util.Arrays.copyOf(a, size); }
    }
}
