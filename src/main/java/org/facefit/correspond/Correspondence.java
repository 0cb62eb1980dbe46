package org.facefit.correspond;

import java.util.Objects;

/**
 * One association of a mesh feature point with a texture point (the paper's §3.2: "the control
 * points on both 3D model and TOI are associated one by one"). Immutable: an edit makes a new one
 * with the same id.
 *
 * @param id      stable id, unique within its {@link Correspondences}; contours refer to it
 * @param mesh    the point on the mesh
 * @param texture the point on the texture, in texture pixels (x right, y down)
 * @param name    optional anatomical name (e.g. a Farkas code {@code "ch_l"}), or {@code null}
 */
public record Correspondence(int id, SurfacePoint mesh, TexturePoint texture, String name) {
    public Correspondence {
        if (id < 0) throw new IllegalArgumentException("correspondence id " + id);
        Objects.requireNonNull(mesh, "mesh");
        Objects.requireNonNull(texture, "texture");
        if (name != null && name.isBlank()) name = null;
    }

    public Correspondence withMesh(SurfacePoint p) { return new Correspondence(id, p, texture, name); }
    public Correspondence withTexture(TexturePoint p) { return new Correspondence(id, mesh, p, name); }
    public Correspondence withName(String n) { return new Correspondence(id, mesh, texture, n); }

    /** The mesh side as a feature point (unnamed correspondences give an empty name). */
    public FeaturePoint featurePoint() { return new FeaturePoint(name == null ? "" : name, mesh); }
}
