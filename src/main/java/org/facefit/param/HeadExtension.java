package org.facefit.param;

import org.facefit.mesh.Mesh;

/**
 * UVs for the rest of the head, continuous with the mapped face region, so the whole head renders
 * sensibly: the texture around the face (hair, ears, background of the photo) wraps the sides and
 * back of the head.
 *
 * <p>The choice: the rest of the head (the triangles outside the region) is an annulus between the
 * face border and the neck opening; it is flattened by the same mean-value system as the face
 * ({@link Parameterizer}) with the face border fixed at its UVs (so the UVs are continuous across it)
 * and the neck loop on a circle around the face, by chord length, at a radius chosen so the band
 * has about the 3D distance from the face border to the neck at the face's UV scale; the neck
 * circle is turned so the neck vertex nearest the first border vertex has the same polar angle.
 * No cut is needed (unlike a cylindrical projection). Other openings outside the region are closed
 * by virtual vertices as in {@link Parameterizer}.
 *
 * <p>Averages of points on a convex inner loop fall inside it, so solved directly the band folds
 * into the face. It is therefore solved in the plane inverted in a circle about the face centre
 * (z ↦ c + r²(z − c)/|z − c|², an involution and a homeomorphism of the punctured plane): there
 * the face border is the outer loop and the neck a small hole, and the result is inverted back.
 * Still no embedding theorem for an annulus; measured on the embedded head in the tests.
 */
public final class HeadExtension {
    private HeadExtension() {}

    /**
     * @param mesh   the head
     * @param region the mapped region (face)
     * @param uv     #V by 2 UVs, valid on the region's vertices
     * @return #V by 2 UVs: the given ones inside the region, the extension outside
     * @see RestOfHead the same as precompute/solve, for repeated solves
     */
    public static double[] extend(Mesh mesh, MeshRegion region, double[] uv) {
        double[] out = uv.clone();
        RestOfHead rest = RestOfHead.precompute(mesh, region, Parameterizer.OrderingKind.NESTED_DISSECTION);
        if (rest != null) rest.solve(out);
        return out;
    }
}
