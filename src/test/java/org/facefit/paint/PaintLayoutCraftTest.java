package org.facefit.paint;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.facespace.ReferenceModel;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.Test;

/**
 * The paint layout follows a crafted face (paper 001 §4, Fig. 3: B is the crafted face's portrait): the standard face
 * keeps its UVs bit for bit; a nose pulled down moves the nose tip's UV by the front-view map of the pull, while the eye
 * corners, which did not move, keep theirs.
 */
class PaintLayoutCraftTest {
    /** The nose tip is pulled down by this, mesh units (decimetres): 5 mm. */
    static final double PULL = 0.05;
    /** Vertices within this of the nose tip follow the pull (with a smooth falloff), mesh units. */
    static final double RADIUS = 0.15;
    /** UV agreement, texture widths. */
    static final double TOL_UV = 1e-9;
    /** At 512 texels the pulled nose tip must move at least this many texels in B. */
    static final double MIN_MOVE_TEXELS = 4;

    @Test
    void theLayoutMovesWithTheCraftedFaceAndNotOtherwise() {
        ReferenceModel ref = ReferenceModel.embedded();
        PaintLayout layout = PaintLayout.of(ref, TextureComponents.vertexLabels(ref));
        Mesh standard = ref.mesh().copy();
        Mesh a = layout.apply(standard), a2 = layout.apply(ref.mesh().copy());
        assertArrayEquals(a.texCoords(), a2.texCoords(), "the standard face's layout is fixed");

        int tip = ref.landmarks().get("prn"), exr = ref.landmarks().get("ex_r"), exl = ref.landmarks().get("ex_l");
        Mesh crafted = ref.mesh().copy();
        double[] p = crafted.positions();
        double[] t = {p[3 * tip], p[3 * tip + 1], p[3 * tip + 2]};
        for (int v = 0; v < crafted.vertexCount(); v++) {
            double d = Math.sqrt(Math.pow(p[3 * v] - t[0], 2) + Math.pow(p[3 * v + 1] - t[1], 2) + Math.pow(p[3 * v + 2] - t[2], 2));
            if (d < RADIUS) p[3 * v + 1] -= PULL * 0.5 * (1 + Math.cos(Math.PI * d / RADIUS));
        }
        crafted.markPositionsChanged();
        Mesh b = layout.apply(crafted);
        double[] f = layout.frontMap();
        double[] du = {f[1] * -PULL, f[3] * -PULL};
        double[] moved = uvMove(a, b, tip);
        assertEquals(du[0], moved[0], TOL_UV, "u of the nose tip");
        assertEquals(du[1], moved[1], TOL_UV, "v of the nose tip");
        assertTrue(Math.hypot(moved[0], moved[1]) * 512 >= MIN_MOVE_TEXELS, "moved " + Math.hypot(moved[0], moved[1]) * 512 + " texels");
        for (int v : new int[] {exr, exl}) assertArrayEquals(new double[] {0, 0}, uvMove(a, b, v), TOL_UV, "eye corner " + v);
        // Up in the face is up in the layout: a pull down moves the tip away from the forehead.
        int n = ref.landmarks().get("n");
        assertTrue(dist(b, tip, n) > dist(a, tip, n), "the nose got longer in B");
    }

    /** How far vertex {@code v}'s first UV moved from {@code a} to {@code b}. */
    static double[] uvMove(Mesh a, Mesh b, int v) {
        int k = corner(a, v);
        int ia = a.triangleTexCoords()[k], ib = b.triangleTexCoords()[k];
        return new double[] {b.texCoords()[2 * ib] - a.texCoords()[2 * ia], b.texCoords()[2 * ib + 1] - a.texCoords()[2 * ia + 1]};
    }

    static double dist(Mesh m, int v, int w) {
        int i = m.triangleTexCoords()[corner(m, v)], j = m.triangleTexCoords()[corner(m, w)];
        return Math.hypot(m.texCoords()[2 * i] - m.texCoords()[2 * j], m.texCoords()[2 * i + 1] - m.texCoords()[2 * j + 1]);
    }

    static int corner(Mesh m, int v) {
        int[] tris = m.triangles();
        for (int k = 0; k < tris.length; k++) if (tris[k] == v) return k;
        throw new AssertionError("vertex " + v + " is in no triangle");
    }
}
