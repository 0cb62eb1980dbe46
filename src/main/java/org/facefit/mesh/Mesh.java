package org.facefit.mesh;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Objects;

/**
 * An indexed triangle mesh: the one geometry type of FaceFit's core.
 *
 * <p>Shapes, in the manner of libigl's documentation:
 * <ul>
 *   <li>{@code positions}: #V by 3, flat, x0 y0 z0 x1 y1 z1 …;</li>
 *   <li>{@code triangles}: #F by 3 vertex indices, flat, counter-clockwise seen from outside;</li>
 *   <li>{@code texCoords}: #T by 2 (u, v with v up, as in OBJ), or {@code null};
 *       {@code triangleTexCoords}: #F by 3 indices into texCoords, one per corner, or {@code null}.
 *       Per-corner indices let a UV seam split a vertex without splitting the geometry; a per-vertex
 *       parameterization (what the mapping computes) uses {@code triangleTexCoords == triangles};</li>
 *   <li>{@code normals}: #N by 3 and {@code triangleNormals}: #F by 3, or both {@code null};</li>
 *   <li>{@code triangleGroups}: #F indices into {@link #groups()} (OBJ {@code g}/{@code usemtl} runs);</li>
 *   <li>{@code triangleSourceFaces}: #F index of the source polygon each triangle came from;</li>
 *   <li>{@code vertexColors}: #V by 3 (r, g, b in 0–1, per vertex, as in PLY or OBJ {@code v x y z r g b}), or {@code null}.</li>
 * </ul>
 *
 * <p>The arrays are live: algorithms that move vertices write into {@link #positions()} and then call
 * {@link #markPositionsChanged()}, so that a renderer re-uploads only what changed (the habit of
 * three.js's {@code BufferAttribute} version counters). The connectivity ({@link #triangles()}) never
 * changes after construction; a topological edit makes a new mesh.
 */
public final class Mesh {

    /** A run of triangles that shared an OBJ group and material in the source file. */
    public record Group(String name, String material) {
        public Group {
            Objects.requireNonNull(name, "name");
        }
    }

    private final double[] positions;
    private final int[] triangles;
    private double[] texCoords;
    private int[] triangleTexCoords;
    private double[] normals;
    private int[] triangleNormals;
    private final int[] triangleGroups;
    private final int[] triangleSourceFaces;
    private final double[] vertexColors;
    private final List<Group> groups;
    private final List<Material> materials;
    private long positionsVersion;
    private long texCoordsVersion;

    private Mesh(Builder b) {
        this.positions = b.positions;
        this.triangles = b.triangles;
        this.texCoords = b.texCoords;
        this.triangleTexCoords = b.triangleTexCoords;
        this.normals = b.normals;
        this.triangleNormals = b.triangleNormals;
        this.vertexColors = b.vertexColors;
        int f = b.triangles.length / 3;
        this.triangleGroups = b.triangleGroups != null ? b.triangleGroups : new int[f];
        if (b.triangleSourceFaces != null) {
            this.triangleSourceFaces = b.triangleSourceFaces;
        } else {
            this.triangleSourceFaces = new int[f];
            for (int i = 0; i < f; i++) triangleSourceFaces[i] = i;
        }
        List<Group> g = new ArrayList<>(b.groups);
        if (g.isEmpty()) g.add(new Group("default", null));
        this.groups = Collections.unmodifiableList(g);
        this.materials = Collections.unmodifiableList(new ArrayList<>(b.materials));
        checkShapes();
    }

    /** Starts a mesh from flat positions (#V by 3) and triangles (#F by 3); the arrays are taken, not copied. */
    public static Builder builder(double[] positions, int[] triangles) {
        return new Builder(positions, triangles);
    }

    /** A mesh with positions and triangles only. */
    public static Mesh of(double[] positions, int[] triangles) {
        return builder(positions, triangles).build();
    }

    private void checkShapes() {
        if (positions.length % 3 != 0) throw new IllegalArgumentException("positions length " + positions.length
                + " is not a multiple of 3");
        if (triangles.length % 3 != 0) throw new IllegalArgumentException("triangles length " + triangles.length
                + " is not a multiple of 3");
        int v = positions.length / 3;
        for (int i = 0; i < triangles.length; i++) {
            if (triangles[i] < 0 || triangles[i] >= v) {
                throw new IllegalArgumentException("triangle " + (i / 3) + " refers to vertex " + triangles[i] + " of " + v);
            }
        }
        checkCorners(texCoords, 2, triangleTexCoords, "texCoords");
        checkCorners(normals, 3, triangleNormals, "normals");
        if (triangleGroups.length != triangles.length / 3) throw new IllegalArgumentException(
                "triangleGroups length differs from the triangle count");
        for (int g : triangleGroups) if (g < 0 || g >= groups.size()) throw new IllegalArgumentException("triangle group " + g
                + " of " + groups.size());
        if (triangleSourceFaces.length != triangles.length / 3) throw new IllegalArgumentException(
                "triangleSourceFaces length differs from the triangle count");
        if (vertexColors != null && vertexColors.length != positions.length) throw new IllegalArgumentException("vertexColors length "
                + vertexColors.length + ", expected " + positions.length);
    }

    private void checkCorners(double[] values, int dim, int[] corners, String what) {
        if ((values == null) != (corners == null)) throw new IllegalArgumentException(what + " and their corner indices go together");
        if (values == null) return;
        if (values.length % dim != 0) throw new IllegalArgumentException(what + " length is not a multiple of " + dim);
        if (corners.length != triangles.length) throw new IllegalArgumentException(what + " corner indices: " + corners.length
                + ", expected " + triangles.length);
        int n = values.length / dim;
        for (int c : corners) if (c < 0 || c >= n) throw new IllegalArgumentException(what + " index " + c + " of " + n);
    }

    public int vertexCount() { return positions.length / 3; }
    public int triangleCount() { return triangles.length / 3; }

    /** #V by 3, live (see the class comment). */
    public double[] positions() { return positions; }
    /** #F by 3, do not modify. */
    public int[] triangles() { return triangles; }
    public boolean hasTexCoords() { return texCoords != null; }
    /** #T by 2, or null. */
    public double[] texCoords() { return texCoords; }
    /** #F by 3 corner indices into {@link #texCoords()}, or null. */
    public int[] triangleTexCoords() { return triangleTexCoords; }
    public boolean hasNormals() { return normals != null; }
    public double[] normals() { return normals; }
    public int[] triangleNormals() { return triangleNormals; }
    public int[] triangleGroups() { return triangleGroups; }
    public int[] triangleSourceFaces() { return triangleSourceFaces; }
    public boolean hasVertexColors() { return vertexColors != null; }
    /** #V by 3 (r, g, b in 0–1), or null. */
    public double[] vertexColors() { return vertexColors; }
    public List<Group> groups() { return groups; }
    public List<Material> materials() { return materials; }

    public double x(int v) { return positions[3 * v]; }
    public double y(int v) { return positions[3 * v + 1]; }
    public double z(int v) { return positions[3 * v + 2]; }

    /** Vertex {@code corner} (0, 1 or 2) of triangle {@code t}. */
    public int vertex(int t, int corner) { return triangles[3 * t + corner]; }

    /**
     * Replaces the texture coordinates. {@code corners} may be {@code null} for a per-vertex
     * parameterization (#V by 2 values), in which case the triangle indices serve as corner indices.
     */
    public void setTexCoords(double[] uv, int[] corners) {
        int[] c = corners != null ? corners : triangles.clone();
        double[] oldUv = texCoords;
        int[] oldC = triangleTexCoords;
        texCoords = uv;
        triangleTexCoords = uv == null ? null : c;
        try {
            checkCorners(texCoords, 2, triangleTexCoords, "texCoords");
        } catch (IllegalArgumentException e) {
            texCoords = oldUv;
            triangleTexCoords = oldC;
            throw e;
        }
        texCoordsVersion++;
    }

    /** Replaces the normals (per-corner indices, or {@code null} for per-vertex normals). */
    public void setNormals(double[] n, int[] corners) {
        int[] c = n == null ? null : (corners != null ? corners : triangles.clone());
        checkCorners(n, 3, c, "normals");
        normals = n;
        triangleNormals = c;
    }

    /** Call after writing into {@link #positions()}. */
    public void markPositionsChanged() { positionsVersion++; }
    /** Call after writing into {@link #texCoords()}. */
    public void markTexCoordsChanged() { texCoordsVersion++; }
    public long positionsVersion() { return positionsVersion; }
    public long texCoordsVersion() { return texCoordsVersion; }

    /** A deep copy: arrays are copied, versions restart. */
    public Mesh copy() {
        Builder b = builder(positions.clone(), triangles.clone())
                .triangleGroups(triangleGroups.clone(), groups)
                .triangleSourceFaces(triangleSourceFaces.clone())
                .materials(materials);
        if (texCoords != null) b.texCoords(texCoords.clone(), triangleTexCoords.clone());
        if (normals != null) b.normals(normals.clone(), triangleNormals.clone());
        if (vertexColors != null) b.vertexColors(vertexColors.clone());
        return b.build();
    }

    @Override
    public String toString() {
        return "Mesh[" + vertexCount() + " vertices, " + triangleCount() + " triangles"
                + (texCoords != null ? ", " + texCoords.length / 2 + " uvs" : "") + "]";
    }

    /** Assembles a {@link Mesh}; arrays passed in are taken, not copied. */
    public static final class Builder {
        private final double[] positions;
        private final int[] triangles;
        private double[] texCoords;
        private int[] triangleTexCoords;
        private double[] normals;
        private int[] triangleNormals;
        private int[] triangleGroups;
        private int[] triangleSourceFaces;
        private double[] vertexColors;
        private final List<Group> groups = new ArrayList<>();
        private final List<Material> materials = new ArrayList<>();

        private Builder(double[] positions, int[] triangles) {
            this.positions = Objects.requireNonNull(positions, "positions");
            this.triangles = Objects.requireNonNull(triangles, "triangles");
        }

        /** Texture coordinates (#T by 2) and per-corner indices (#F by 3; null = per vertex). */
        public Builder texCoords(double[] uv, int[] corners) {
            this.texCoords = uv;
            this.triangleTexCoords = uv == null ? null : (corners != null ? corners : triangles.clone());
            return this;
        }

        public Builder normals(double[] n, int[] corners) {
            this.normals = n;
            this.triangleNormals = n == null ? null : (corners != null ? corners : triangles.clone());
            return this;
        }

        public Builder triangleGroups(int[] perTriangle, List<Group> groupList) {
            this.triangleGroups = perTriangle;
            this.groups.clear();
            this.groups.addAll(groupList);
            return this;
        }

        public Builder triangleSourceFaces(int[] perTriangle) {
            this.triangleSourceFaces = perTriangle;
            return this;
        }

        /** Per-vertex colours, #V by 3 (r, g, b in 0–1), or null. */
        public Builder vertexColors(double[] rgb) {
            this.vertexColors = rgb;
            return this;
        }

        public Builder materials(List<Material> list) {
            this.materials.clear();
            this.materials.addAll(list);
            return this;
        }

        public Mesh build() {
            return new Mesh(this);
        }
    }
}
