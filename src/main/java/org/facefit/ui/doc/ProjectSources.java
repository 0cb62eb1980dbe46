package org.facefit.ui.doc;

import java.nio.file.Path;
import java.util.Arrays;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;

/**
 * What opening another mesh or texture does to a project (File → Open mesh…, Open texture…): the
 * project's source reference changes, and its correspondences are kept valid where they can be.
 *
 * <ul>
 *   <li>Mesh ends ({@link SurfacePoint}: a vertex id or a triangle with barycentric coordinates) stay
 *       valid on a mesh with the same vertex count and the same triangles ({@link #sameTopology});
 *       on any other mesh they do not, and the user chooses: {@link #reattachMeshPoints re-attach}
 *       each to the nearest vertex of the new mesh (by its 3D position on the old one; right for a
 *       remeshed or subdivided copy of the same head), {@link #clearPoints clear} all points, or
 *       cancel. A correspondence always has both ends (docs/project-format.md), so texture points
 *       alone cannot be kept.</li>
 *   <li>Texture ends are in texture pixels; on a texture of another size they are
 *       {@link #scaleTexturePoints scaled} by the ratio of the sizes, so they stay on the same
 *       features when the new image is the same picture at another resolution (a different picture
 *       needs its points moved in any case).</li>
 * </ul>
 * Headless (no Swing); the window asks the questions ({@code ui.SourceChanges}).
 */
public final class ProjectSources {
    private ProjectSources() { }

    /** Whether the mesh ends of correspondences made on {@code a} are valid on {@code b}: same vertex count, same triangles. */
    public static boolean sameTopology(Mesh a, Mesh b) {
        return a.vertexCount() == b.vertexCount() && Arrays.equals(a.triangles(), b.triangles());
    }

    /**
     * The source to write for {@code file}: relative (with '/') when it lies in the project's folder,
     * else absolute. An untitled project (no folder yet) gets the absolute path; Save As rebases it.
     */
    public static String sourceFor(Project p, Path file) {
        Path abs = file.toAbsolutePath().normalize();
        Path base = p.baseDirectory();
        if (base != null && abs.startsWith(base.toAbsolutePath().normalize())) {
            return base.toAbsolutePath().normalize().relativize(abs).toString().replace('\\', '/');
        }
        return abs.toString();
    }

    /** Multiplies every texture point's x by {@code sx} and y by {@code sy} (pixels, origin at the top-left corner). */
    public static void scaleTexturePoints(Project p, double sx, double sy) {
        if (!(sx > 0) || !(sy > 0) || !Double.isFinite(sx) || !Double.isFinite(sy)) throw new IllegalArgumentException(
                "texture scale must be positive, got " + sx + " × " + sy);
        for (Correspondence c : p.correspondences().all()) {
            p.correspondences().moveTexturePoint(c.id(), new TexturePoint(c.texture().x() * sx, c.texture().y() * sy));
        }
    }

    /**
     * Moves every mesh end to the vertex of {@code neu} nearest to its 3D position on {@code old}
     * (brute force: K points × V vertices). Contours keep their ids; stored template parameters stay.
     */
    public static void reattachMeshPoints(Project p, Mesh old, Mesh neu) {
        if (neu.vertexCount() == 0) throw new IllegalArgumentException("the new mesh has no vertices");
        double[] q = new double[3];
        for (Correspondence c : p.correspondences().all()) {
            c.mesh().position(old, q);
            int best = 0;
            double bestD = Double.MAX_VALUE;
            for (int v = 0; v < neu.vertexCount(); v++) {
                double dx = neu.x(v) - q[0], dy = neu.y(v) - q[1], dz = neu.z(v) - q[2];
                double d = dx * dx + dy * dy + dz * dz;
                if (d < bestD) { bestD = d; best = v; }
            }
            p.correspondences().moveMeshPoint(c.id(), SurfacePoint.ofVertex(best));
        }
    }

    /** Removes every correspondence, contour and stored template setting (they all refer to the old mesh). */
    public static void clearPoints(Project p) {
        p.correspondences().clear();
        for (FeatureContour c : p.contours()) p.removeContour(c.name());
        for (String t : p.templates().keySet().toArray(String[]::new)) p.removeTemplate(t);
    }
}
