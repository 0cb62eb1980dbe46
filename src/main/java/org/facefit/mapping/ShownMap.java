package org.facefit.mapping;

import java.util.Arrays;
import org.facefit.mapping.MappingSession.Stage;
import org.facefit.mesh.Mesh;

/**
 * The map a session shows: the {@link UntangleStage}'s fold-free copy of the {@link FaceMap}'s
 * linear UVs (or the linear UVs themselves while no untangled copy is current), written to the
 * mesh's texture coordinates after every change.
 */
final class ShownMap {
    private final Mesh mesh;
    private final FaceMap map;
    private final UntangleStage untangle;
    private final StageClock clock;
    /** The corner table last found equal to the triangles (identity cache: skips a #T·3 compare per write). */
    private int[] uvCornersChecked, uvTrianglesChecked;

    ShownMap(Mesh mesh, FaceMap map, UntangleStage untangle, StageClock clock) {
        this.mesh = mesh;
        this.map = map;
        this.untangle = untangle;
        this.clock = clock;
    }

    UntangleStage untangle() { return untangle; }

    /** The shown UVs (#V by 2; not a copy). */
    double[] uvs() { return untangle.shown(map.uv); }

    /** Maps the face and the rest of the head in full, untangles and writes the result. */
    void remapAndUntangle() {
        map.remap(Stage.MAP, true);
        write();
        untangleAndWrite();
    }

    /**
     * Ends an interactive texture-point move: recomputes the linear map in full (bit for bit a fresh
     * solve's, not the rank-one updates' round-off) and untangles it; a no-op when nothing moved since
     * the last untangle. Off, the untangle stage only extends a pending rest of the head.
     */
    void settle() {
        if (map.restPending && !untangle.enabled()) refreshRest();
        if (untangle.isStale() || (untangle.enabled() && !untangle.present()) || map.restPending) {
            map.restPending = false;
            untangle.invalidate();
            remapAndUntangle();
        }
    }

    /** Whether the shown UVs are the untangle stage's result for the current linear map. */
    boolean isSettled() {
        return !map.restPending && (!untangle.enabled() || (untangle.present() && !untangle.isStale()));
    }

    /**
     * Moves a texture point in the linear map ({@link FaceMap#moveTexturePoint}); the shown map
     * follows the linear change (an untangle preview, O(#V), no solve) and is written.
     *
     * @return false when the point drives no control (nothing changed)
     */
    boolean moveTexturePoint(int id, double x, double y, boolean mapped) {
        double[] before = untangle.present() && mapped ? map.uv.clone() : null;
        if (!map.moveTexturePoint(id, x, y, mapped)) return false;
        if (before != null) untangle.preview(before, map.uv);
        else untangle.invalidate();
        write();
        return true;
    }

    /** Untangles the linear map (extending the rest of the head first when pending) and writes the result. */
    void untangleAndWrite() {
        map.extendPendingRest();
        long t0 = System.nanoTime();
        untangle.run(map.uv);
        write();
        clock.timeSince(Stage.UNTANGLE, t0);
    }

    /**
     * Extends a pending rest of the head (a back-substitution over the whole rest of the head, 7 ms
     * at 51k vertices: deferred by texture-point moves); the shown map follows the change like a preview.
     */
    void refreshRest() {
        if (!map.restPending) return;
        map.restPending = false;
        if (map.rest == null) return;
        double[] before = untangle.present() ? map.uv.clone() : null;
        map.rest.solve(map.uv);
        if (before != null) untangle.preview(before, map.uv);
        write();
    }

    /** Writes the shown UVs into the mesh (in place when its corner table is its triangles). */
    void write() {
        double[] uv = uvs();
        double[] tc = mesh.texCoords();
        int[] corners = mesh.triangleTexCoords();
        boolean same = corners != null && corners == uvCornersChecked && mesh.triangles() == uvTrianglesChecked;
        if (!same && corners != null && Arrays.equals(corners, mesh.triangles())) {
            uvCornersChecked = corners;
            uvTrianglesChecked = mesh.triangles();
            same = true;
        }
        if (tc != null && tc.length == uv.length && same) {
            System.arraycopy(uv, 0, tc, 0, uv.length);
            mesh.markTexCoordsChanged();
        } else {
            mesh.setTexCoords(uv.clone(), mesh.triangles().clone());
        }
    }
}
