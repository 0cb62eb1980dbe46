package org.facefit.ui.view;

import org.facefit.mesh.Mesh;
import org.facefit.texture.OpeningCaps;

/**
 * What the 3D view draws for a mapped head: the head with the caps behind its mouth and eye openings
 * ({@link OpeningCaps}), a mesh of its own that follows the head. The head stays the editor's mesh
 * (the mapping session writes its positions and UVs); the drawn mesh is refreshed from it when its
 * version counters move, on the drawing thread at rest and on the drag worker during a drag (while the
 * renderer reads only the frames that worker hands over).
 */
final class CappedHead {
    private final OpeningCaps.Plan plan;
    private final Mesh head;
    private final Mesh drawn;
    private long positionsSeen = -1, texCoordsSeen = -1;

    CappedHead(OpeningCaps.Plan plan, Mesh head) {
        if (plan.headVertices() != head.vertexCount()) {
            throw new IllegalArgumentException("caps planned for " + plan.headVertices() + " vertices, the head has " + head.vertexCount());
        }
        this.plan = plan;
        this.head = head;
        this.drawn = plan.newMesh();
    }

    /** What the caps are made by. */
    OpeningCaps.Plan plan() { return plan; }

    /** The head these caps follow. */
    Mesh head() { return head; }

    /** The mesh to draw: the head and its caps. */
    Mesh drawn() { return drawn; }

    /** Brings the drawn mesh up to the head's current positions and UVs; returns it. */
    Mesh sync() {
        if (head.positionsVersion() == positionsSeen && head.texCoordsVersion() == texCoordsSeen) return drawn;
        positionsSeen = head.positionsVersion();
        texCoordsSeen = head.texCoordsVersion();
        plan.update(head.positions(), vertexUvs(head), drawn);
        return drawn;
    }

    /** A new capped mesh of the head as it is now (an export). */
    Mesh copy() {
        Mesh m = plan.newMesh();
        plan.update(head.positions(), vertexUvs(head), m);
        return m;
    }

    /** The head's per-vertex UVs, or zeros when it has none per vertex (not mapped). */
    private static double[] vertexUvs(Mesh head) {
        double[] tc = head.texCoords();
        return tc != null && tc.length == 2 * head.vertexCount() ? tc : new double[2 * head.vertexCount()];
    }
}
