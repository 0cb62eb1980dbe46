package org.facefit.project;

import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;

/**
 * The painted face kept in the project (paper 001 §4): the texture painted from an example photo by facial texture
 * analogies, the paint layout's UVs that map it onto a face of the reference topology, the face's positions as
 * painted, and where it came from (the example photo, the face, the options and seed). Written by {@link PaintingIO}
 * as the project's {@code paint} section (docs/project-format.md); immutable.
 *
 * @param example   the example photo's source: {@value Project#EMBEDDED_PORTRAIT} or a path (relative paths resolve
 *                  against the project's folder, as the mesh and texture do)
 * @param face      which face was painted, for the user: {@code "standard face"}, {@code "crafted face"} or a file
 * @param method    the painting's method (one line, as the painting names itself)
 * @param options   the painting's options by name (sizes, seed, analogy parameters): numbers, booleans or strings
 * @param positions the painted face's vertex positions, x0, y0, z0, x1, … (mesh units)
 * @param uv        the paint layout's texture coordinates, u0, v0, u1, … (OpenGL convention, v up)
 * @param triangleUv per triangle corner its index into {@code uv}, three per triangle in the face's triangle order
 * @param png       the texture, PNG bytes exactly as written (an opaque RGBA image)
 */
public record ProjectPainting(String example, String face, String method, Map<String, Object> options, double[] positions,
                              double[] uv, int[] triangleUv, byte[] png) {
    public ProjectPainting {
        Objects.requireNonNull(example, "example");
        Objects.requireNonNull(face, "face");
        Objects.requireNonNull(method, "method");
        for (Map.Entry<String, Object> e : options.entrySet()) {
            Object v = e.getValue();
            if (!(v instanceof Number || v instanceof Boolean || v instanceof String)) {
                throw new IllegalArgumentException("option " + e.getKey() + " is not a number, boolean or string");
            }
        }
        options = Collections.unmodifiableMap(new LinkedHashMap<>(options));
        if (positions.length == 0 || positions.length % 3 != 0) throw new IllegalArgumentException("positions: "
                + positions.length + " numbers, not a positive multiple of 3");
        if (uv.length == 0 || uv.length % 2 != 0) throw new IllegalArgumentException("uv: " + uv.length
                + " numbers, not a positive multiple of 2");
        if (triangleUv.length == 0 || triangleUv.length % 3 != 0) throw new IllegalArgumentException("triangleUv: "
                + triangleUv.length + " indices, not a positive multiple of 3");
        for (int i = 0; i < triangleUv.length; i++) {
            if (triangleUv[i] < 0 || triangleUv[i] >= uv.length / 2) throw new IllegalArgumentException("triangleUv[" + i
                    + "] = " + triangleUv[i] + " is outside the " + uv.length / 2 + " texture coordinates");
        }
        positions = positions.clone();
        uv = uv.clone();
        triangleUv = triangleUv.clone();
        png = png.clone();
    }

    @Override
    public double[] positions() { return positions.clone(); }

    @Override
    public double[] uv() { return uv.clone(); }

    @Override
    public int[] triangleUv() { return triangleUv.clone(); }

    @Override
    public byte[] png() { return png.clone(); }

    /** The painted face's vertex count. */
    public int vertexCount() { return positions.length / 3; }

    /** The same painting from another example source (the path rebased for another folder). */
    public ProjectPainting withExample(String source) {
        return new ProjectPainting(source, face, method, options, positions, uv, triangleUv, png);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof ProjectPainting p && example.equals(p.example) && face.equals(p.face) && method.equals(p.method)
                && options.equals(p.options) && Arrays.equals(positions, p.positions) && Arrays.equals(uv, p.uv)
                && Arrays.equals(triangleUv, p.triangleUv) && Arrays.equals(png, p.png);
    }

    @Override
    public int hashCode() {
        return Objects.hash(example, face, method, options, Arrays.hashCode(positions), Arrays.hashCode(uv),
                Arrays.hashCode(triangleUv), Arrays.hashCode(png));
    }

    @Override
    public String toString() {
        return "ProjectPainting[" + example + " on " + face + ", " + png.length + " PNG bytes]";
    }
}
