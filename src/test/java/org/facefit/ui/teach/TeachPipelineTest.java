package org.facefit.ui.teach;

import static org.junit.jupiter.api.Assertions.*;

import org.facefit.project.Project;
import org.facefit.teach.StageFile;
import org.facefit.teach.TeachData;
import org.facefit.teach.TeachPipeline;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

class TeachPipelineTest {
    /** Sums and reproductions of normalised weights: a few ulps of a 10-term sum. */
    static final double TOL_WEIGHTS = 1e-9;
    /** The flattening is solved by LU to rounding; reproduction of a vertex from its ring. */
    static final double TOL_REPRODUCE = 1e-9;

    static TeachData data;

    @BeforeAll
    static void compute() throws Exception {
        data = TeachFixture.defaultProject();
    }

    @Test
    void meanValueWeightsSumToOneAndReproduceTheFlattenedVertex() {
        TeachData.VertexWeights w = data.weights();
        assertTrue(TeachPipeline.isInterior(data, w.vertex()));
        double sum = 0, x = 0, y = 0;
        double[] f = data.flatUV();
        for (int j = 0; j < w.ring().length; j++) {
            assertTrue(w.lambda()[j] > 0, "mean value weights are positive");
            sum += w.lambda()[j];
            x += w.lambda()[j] * f[2 * w.ring()[j]];
            y += w.lambda()[j] * f[2 * w.ring()[j] + 1];
        }
        assertEquals(1, sum, TOL_WEIGHTS);
        assertEquals(f[2 * w.vertex()], x, TOL_REPRODUCE);
        assertEquals(f[2 * w.vertex() + 1], y, TOL_REPRODUCE);
        double angles = 0;
        for (double a : w.angles()) angles += a;
        assertTrue(angles > 0 && angles < 4 * Math.PI);
    }

    @Test
    void transferReproducesTheMappedUv() throws Exception {
        // the paper's transfer (contour polygons only): on the default project without the lips' outline,
        // whose points are interior point constraints that add a correction field to the transferred UVs
        Project plain = Project.defaultProject();
        org.facefit.correspond.FeatureContour outline = plain.contour(org.facefit.correspond.FeatureContour.Name.MOUTH_OUTER).orElseThrow();
        plain.removeContour(outline.name());
        for (int id : outline.ids()) plain.correspondences().remove(id);
        TeachData data = TeachPipeline.compute(plain);
        TeachData.Transfer t = data.transfer();
        double sum = 0;
        for (double m : t.mu()) sum += m;
        assertEquals(1, sum, TOL_WEIGHTS);
        int v = t.vertex();
        // independent formula vs the session's barycentric mapper
        assertEquals(data.uv()[2 * v], t.uv()[0], TOL_WEIGHTS);
        assertEquals(data.uv()[2 * v + 1], t.uv()[1], TOL_WEIGHTS);
        // mean value coordinates reproduce the point itself from the flattened polygon (linear precision)
        double x = 0, y = 0;
        for (int p = 0; p < t.polygonSize(); p++) { x += t.mu()[p] * t.flatPolygon()[2 * p]; y += t.mu()[p] * t.flatPolygon()[2 * p + 1]; }
        assertEquals(t.flatPoint()[0], x, TOL_WEIGHTS);
        assertEquals(t.flatPoint()[1], y, TOL_WEIGHTS);
    }

    @Test
    void projectCopyIsEqualAndIndependent() throws Exception {
        Project p = Project.defaultProject();
        Project c = TeachPipeline.copyOf(p);
        assertEquals(p.correspondences().size(), c.correspondences().size());
        assertEquals(p.contours(), c.contours());
        assertEquals(p.correspondences().get(3), c.correspondences().get(3));
        c.correspondences().remove(c.correspondences().get(0).id());
        assertEquals(c.correspondences().size() + 1, p.correspondences().size());
    }

    @Test
    void withoutMouthAndEyesThereIsNoTemplateStageButEveryStageExports(@org.junit.jupiter.api.io.TempDir java.nio.file.Path dir) throws Exception {
        Project p = Project.defaultProject();
        for (org.facefit.correspond.FeatureContour.Name n : new org.facefit.correspond.FeatureContour.Name[] {
                org.facefit.correspond.FeatureContour.Name.MOUTH_INNER, org.facefit.correspond.FeatureContour.Name.LEFT_EYE,
                org.facefit.correspond.FeatureContour.Name.RIGHT_EYE}) p.removeContour(n);
        TeachData d = TeachPipeline.compute(p);
        assertTrue(d.templates().isEmpty());
        assertNull(d.remap());
        assertEquals(1, d.transfer().loopStarts().length - 1, "only the border polygon");
        for (StageFile w : StageExporter.exportAll(d, dir)) assertTrue(java.nio.file.Files.size(w.png()) > 0);
    }

    @Test
    void withoutBorderTheMessageSaysWhy() {
        Project p = Project.defaultProject();
        p.removeContour(org.facefit.correspond.FeatureContour.Name.FACE_BORDER);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> TeachPipeline.compute(p));
        assertFalse(e.getMessage().contains("\n"), e.getMessage());
    }

    @Test
    void otherVertexAndTemplates() {
        int other = -1;
        for (int v : data.regionVertices()) if (v != data.weights().vertex() && TeachPipeline.isInterior(data, v)) { other = v; break; }
        TeachData d2 = TeachPipeline.withVertex(data, other);
        assertEquals(other, d2.weights().vertex());
        assertEquals(other, d2.transfer().vertex());
        assertFalse(data.templates().isEmpty(), "the default project has a mouth contour");
        assertNotNull(data.remap());
        assertNotEquals(data.remap().before(), data.remap().after());
        System.out.println(data.quality().summary());
        System.out.println(data.remap().parameter() + " " + data.remap().before() + " -> " + data.remap().after() + ": " + data.remap().qualityAfter().summary());
    }
}
