package org.facefit.facespace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.HashSet;
import java.util.Map;
import java.util.Set;
import org.facefit.anthropometry.AnthropometryReport;
import org.facefit.anthropometry.AnthropometryTable;
import org.facefit.anthropometry.ConstraintSet;
import org.facefit.anthropometry.FaceMeasurer;
import org.facefit.anthropometry.SourceSet;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.junit.jupiter.api.Test;

class ReferenceModelTest {
    private static final double MIRROR = 1e-4;

    @Test
    void curvesAreEdgeChainsAndLoopsAreClosed() {
        ReferenceModel ref = ReferenceModel.embedded();
        MeshTopology topo = MeshTopology.of(ref.mesh());
        for (ContourCurve c : ContourCurve.values()) {
            int[] chain = ref.curve(c);
            int n = c.closed() ? chain.length : chain.length - 1;
            for (int i = 0; i < n; i++) {
                int a = chain[i], b = chain[(i + 1) % chain.length];
                boolean edge = false;
                for (int w : topo.neighbors(a)) edge |= w == b;
                assertTrue(edge, c + ": " + a + "-" + b + " is not an edge");
            }
        }
    }

    @Test
    void curvesPassTheirLandmarksAndLeftMirrorsRight() {
        ReferenceModel ref = ReferenceModel.embedded();
        Map<String, Integer> lm = ref.landmarks();
        assertTrue(contains(ref.curve(ContourCurve.UPPER_LIP), lm.get("ls")));
        assertTrue(contains(ref.curve(ContourCurve.LOWER_LIP), lm.get("li")));
        assertTrue(contains(ref.curve(ContourCurve.NOSE), lm.get("sn")));
        assertTrue(contains(ref.curve(ContourCurve.RIGHT_EYE), lm.get("en_r")));
        assertTrue(contains(ref.curve(ContourCurve.LEFT_EYE), lm.get("ex_l")));
        Mesh m = ref.mesh();
        for (Map.Entry<String, Integer> e : lm.entrySet()) {
            if (!e.getKey().endsWith("_r")) {
                if (!e.getKey().endsWith("_l")) assertEquals(0, m.x(e.getValue()), MIRROR, e.getKey() + " is on the midline");
                continue;
            }
            int r = e.getValue(), l = lm.get(e.getKey().replace("_r", "_l"));
            assertEquals(-m.x(r), m.x(l), MIRROR, e.getKey());
            assertEquals(m.y(r), m.y(l), MIRROR, e.getKey());
            assertTrue(m.x(r) < 0, e.getKey() + " is on the character's right (-x)");
        }
        int[] br = ref.curve(ContourCurve.RIGHT_EYEBROW), bl = ref.curve(ContourCurve.LEFT_EYEBROW);
        for (int i = 0; i < br.length; i++) assertEquals(-m.x(br[i]), m.x(bl[i]), MIRROR);
    }

    @Test
    void regionsAreDisjointAndHoldTheirCurves() {
        ReferenceModel ref = ReferenceModel.embedded();
        Set<Integer> seen = new HashSet<>();
        for (FaceRegion r : FaceRegion.values()) {
            assertTrue(ref.region(r).length > 20, r + " has vertices");
            for (int v : ref.region(r)) assertTrue(seen.add(v), "vertex " + v + " is in two regions");
        }
        for (int v : ref.curve(ContourCurve.LEFT_EYE)) assertTrue(contains(ref.region(FaceRegion.EYES), v));
        for (int v : ref.curve(ContourCurve.UPPER_LIP)) assertTrue(contains(ref.region(FaceRegion.MOUTH), v));
        for (int v : ref.curve(ContourCurve.RIGHT_EYEBROW)) assertTrue(contains(ref.region(FaceRegion.EYEBROWS), v));
    }

    /** Every measurement of the default norms can be taken on the reference, and most lie within ±2 SD. */
    @Test
    void referenceHasEveryLandmarkTheNormsUse() {
        ReferenceModel ref = ReferenceModel.embedded();
        AnthropometryTable table = AnthropometryTable.embedded();
        for (String sex : new String[] {"F", "M"}) {
            ConstraintSet set = table.constraintSet(SourceSet.WEINBERG_2016, sex);
            AnthropometryReport r = new FaceMeasurer(set, 100).measure(ref.mesh().positions(), ref.landmarks());
            for (AnthropometryReport.MeasuredValue v : r.measurements()) assertEquals(null, v.missing(), v.measurement().id());
            assertTrue(r.fractionWithin(2) > 0.5, sex + ": " + r.toTable());
        }
    }

    @Test
    void badFilesNameTheProblem() {
        Mesh head = EmbeddedData.genericHead();
        IOException e = assertThrows(IOException.class, () -> ReferenceModel.read(in("{\"format\":\"x\"}"), "f.json", head));
        assertEquals("f.json: not a facefit-reference-face file", e.getMessage());
        String bad = "{\"format\":\"facefit-reference-face\",\"version\":1,\"landmarks\":{\"n\":99999}}";
        e = assertThrows(IOException.class, () -> ReferenceModel.read(in(bad), "f.json", head));
        assertEquals("f.json: landmark n: 99999 is not a vertex of the 3260-vertex mesh", e.getMessage());
    }

    private static boolean contains(int[] a, int v) {
        for (int x : a) if (x == v) return true;
        return false;
    }

    private static ByteArrayInputStream in(String s) {
        return new ByteArrayInputStream(s.getBytes(StandardCharsets.UTF_8));
    }
}
