package org.facefit.correspond;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.BitSet;
import java.util.HashSet;
import java.util.Map;
import java.util.Set;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.junit.jupiter.api.Test;

/** The checked landmarks of the embedded head agree with anatomy and with the mesh. */
class HeadLandmarksTest {
    /** The hm08 head is mirror-symmetric to float precision of its OBJ (4 decimals). */
    static final double TOL_MIRROR = 1e-4;
    /** Midline landmarks lie on x = 0. */
    static final double TOL_MIDLINE = 1e-4;
    /** The front of the ears is at about z = 0.65 dm; the face border stays in front of it. */
    static final double EAR_FRONT_Z = 0.65;

    static final Mesh HEAD = EmbeddedData.genericHead();
    static final MeshTopology TOPO = MeshTopology.of(HEAD);
    static final HeadLandmarks LM = HeadLandmarks.embedded();

    @Test
    void sidesAndMidlineAreWhereTheirNamesSay() {
        for (Map.Entry<String, Integer> e : LM.all().entrySet()) {
            int v = e.getValue();
            assertTrue(v >= 0 && v < HEAD.vertexCount(), e.getKey() + " vertex exists");
            String n = e.getKey();
            if (n.endsWith("_l")) {
                assertTrue(HEAD.x(v) > 0, n + " is on the character's left (+x)");
                int r = LM.vertex(n.substring(0, n.length() - 2) + "_r");
                assertEquals(-HEAD.x(v), HEAD.x(r), TOL_MIRROR, n + " mirrors its right partner");
                assertEquals(HEAD.y(v), HEAD.y(r), TOL_MIRROR);
                assertEquals(HEAD.z(v), HEAD.z(r), TOL_MIRROR);
            } else if (!n.endsWith("_r")) {
                assertEquals(0, HEAD.x(v), TOL_MIDLINE, n + " is on the midline");
            }
        }
    }

    @Test
    void profileLandmarksRunTopToBottomAndPronasaleIsMostAnterior() {
        String[] topDown = {"g", "n", "prn", "sn", "ls", "sto_upper", "sto_lower", "li", "sl", "pg", "gn", "me"};
        for (int i = 1; i < topDown.length; i++) {
            assertTrue(HEAD.y(LM.vertex(topDown[i - 1])) > HEAD.y(LM.vertex(topDown[i])), topDown[i - 1] + " above " + topDown[i]);
        }
        int prn = LM.vertex("prn");
        for (int v = 0; v < HEAD.vertexCount(); v++) assertTrue(HEAD.z(v) <= HEAD.z(prn), "pronasale is the most anterior vertex");
        // nasion is the deepest midline point between glabella and pronasale; sublabiale between li and pg
        assertTrue(HEAD.z(LM.vertex("n")) < HEAD.z(LM.vertex("g")) && HEAD.z(LM.vertex("n")) < HEAD.z(LM.vertex("prn")));
        assertTrue(HEAD.z(LM.vertex("sl")) < HEAD.z(LM.vertex("li")) && HEAD.z(LM.vertex("sl")) < HEAD.z(LM.vertex("pg")));
    }

    @Test
    void eyeAndMouthContoursAreTheMeshOpeningsWithTheirLandmarksOnThem() {
        for (String side : new String[] {"l", "r"}) {
            int[] eye = LM.contour(side.equals("l") ? FeatureContour.Name.LEFT_EYE : FeatureContour.Name.RIGHT_EYE).orElseThrow();
            assertIsBoundaryLoop(eye);
            Set<Integer> on = asSet(eye);
            for (String n : new String[] {"en", "ex", "ps", "pi"}) assertTrue(on.contains(LM.vertex(n + "_" + side)), n + "_" + side + " on the eye opening");
            int en = LM.vertex("en_" + side), ex = LM.vertex("ex_" + side), ps = LM.vertex("ps_" + side), pi = LM.vertex("pi_" + side);
            assertTrue(Math.abs(HEAD.x(ex)) > Math.abs(HEAD.x(en)), "exocanthion is lateral of endocanthion");
            for (int v : eye) {
                assertTrue(Math.abs(HEAD.x(v)) >= Math.abs(HEAD.x(en)) && Math.abs(HEAD.x(v)) <= Math.abs(HEAD.x(ex)), "canthi are the eye's extremes");
                assertTrue(HEAD.y(v) <= HEAD.y(ps) && HEAD.y(v) >= HEAD.y(pi), "ps / pi are the highest / lowest lid points");
            }
        }
        int[] mouth = LM.contour(FeatureContour.Name.MOUTH_INNER).orElseThrow();
        assertIsBoundaryLoop(mouth);
        Set<Integer> on = asSet(mouth);
        for (String n : new String[] {"ch_l", "ch_r", "sto_upper", "sto_lower"}) assertTrue(on.contains(LM.vertex(n)), n + " on the mouth opening");
    }

    @Test
    void faceBorderIsAnEdgeLoopInFrontOfTheEarsAroundEyesAndMouth() {
        int[] border = LM.contour(FeatureContour.Name.FACE_BORDER).orElseThrow();
        assertEquals(border.length, asSet(border).size(), "simple loop: no vertex twice");
        for (int k = 0; k < border.length; k++) {
            assertTrue(TOPO.edgeBetween(border[k], border[(k + 1) % border.length]) >= 0, "consecutive border vertices share an edge");
            assertTrue(HEAD.z(border[k]) > EAR_FRONT_Z, "border vertex " + border[k] + " is in front of the ears");
        }
        int seed = TOPO.vertexTriangles(LM.vertex("prn"))[0];
        BitSet face = ContourRegion.enclosed(TOPO, HEAD.triangleCount(), border, seed);
        for (String n : new String[] {"en_l", "ex_r", "ch_l", "ch_r", "n", "gn"}) {
            for (int t : TOPO.vertexTriangles(LM.vertex(n))) assertTrue(face.get(t), n + " lies inside the face border");
        }
        int back = 0;
        for (int v = 0; v < HEAD.vertexCount(); v++) if (HEAD.z(v) < HEAD.z(back)) back = v;
        for (int t : TOPO.vertexTriangles(back)) assertTrue(!face.get(t), "the back of the head is outside the face border");
        double faceArea = 0, total = 0;
        for (int t = 0; t < HEAD.triangleCount(); t++) {
            double a = area(t);
            total += a;
            if (face.get(t)) faceArea += a;
        }
        assertTrue(faceArea < total / 2, "the face is less than half the head's area: " + faceArea / total);
        assertTrue(faceArea > total / 10, "the face is more than a tenth of the head's area: " + faceArea / total);
    }

    private static double area(int t) {
        int a = HEAD.vertex(t, 0), b = HEAD.vertex(t, 1), c = HEAD.vertex(t, 2);
        double ux = HEAD.x(b) - HEAD.x(a), uy = HEAD.y(b) - HEAD.y(a), uz = HEAD.z(b) - HEAD.z(a);
        double vx = HEAD.x(c) - HEAD.x(a), vy = HEAD.y(c) - HEAD.y(a), vz = HEAD.z(c) - HEAD.z(a);
        double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
        return 0.5 * Math.sqrt(cx * cx + cy * cy + cz * cz);
    }

    private static void assertIsBoundaryLoop(int[] loop) {
        for (int[] b : TOPO.boundaryLoops()) {
            if (asSet(b).equals(asSet(loop))) {
                int k = 0;
                while (b[k] != loop[0]) k++;
                int[] rotated = new int[b.length];
                for (int i = 0; i < b.length; i++) rotated[i] = b[(k + i) % b.length];
                assertArrayEquals(rotated, loop, "same order as the mesh boundary loop");
                return;
            }
        }
        throw new AssertionError("not a boundary loop of the head");
    }

    private static Set<Integer> asSet(int[] a) {
        Set<Integer> s = new HashSet<>();
        for (int v : a) s.add(v);
        return s;
    }
}
