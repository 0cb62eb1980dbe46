package org.facefit.correspond;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.junit.jupiter.api.Test;

class TextureContourTest {
    static final double TOL = 1e-12;

    private static ContourPath square() {
        Mesh m = GridMeshes.grid(4);
        MeshTopology t = MeshTopology.of(m);
        // corners of a 2×2 square and one extra feature point on its bottom edge: uneven segments
        int[] f = {GridMeshes.id(4, 1, 1), GridMeshes.id(4, 2, 1), GridMeshes.id(4, 3, 1), GridMeshes.id(4, 3, 3), GridMeshes.id(4, 1, 3)};
        return ContourPath.throughVertices(m, t, f, true);
    }

    private static final List<TexturePoint> FEATURES = List.of(
            new TexturePoint(10, 100), new TexturePoint(30, 104), new TexturePoint(50, 100),
            new TexturePoint(50, 20), new TexturePoint(10, 20));

    @Test
    void featurePointsMapToThemselves() {
        ContourPath p = square();
        TextureContour tc = TextureContour.of(p);
        double[] pts = tc.points(FEATURES);
        for (int j = 0; j < p.featureCount(); j++) {
            int k = p.featureIndex(j);
            assertEquals(FEATURES.get(j).x(), pts[2 * k], TOL);
            assertEquals(FEATURES.get(j).y(), pts[2 * k + 1], TOL);
        }
    }

    @Test
    void pointsBetweenFeaturesSitAtTheMeshArcLengthFraction() {
        ContourPath p = square();
        TextureContour tc = TextureContour.of(p);
        // chain: (1,1) (2,1) (3,1) (3,2) (3,3) (2,3) (1,3) (1,2); (3,2) is halfway from feature 2 to feature 3
        int k = 3;
        assertEquals(2, tc.featureA(k));
        assertEquals(3, tc.featureB(k));
        assertEquals(0.5, tc.weightB(k), TOL);
        TexturePoint q = tc.point(k, FEATURES);
        assertEquals(50, q.x(), TOL);
        assertEquals(60, q.y(), TOL);
        // the last chain vertex (1,2) closes the loop: halfway from feature 4 back to feature 0
        int last = p.size() - 1;
        assertEquals(4, tc.featureA(last));
        assertEquals(0, tc.featureB(last));
        assertEquals(0.5, tc.weightA(last), TOL);
    }

    @Test
    void weightMatrixRowsSumToOneAndReproduceThePoints() {
        ContourPath p = square();
        TextureContour tc = TextureContour.of(p);
        double[][] w = tc.weightMatrix();
        double[] pts = tc.points(FEATURES);
        for (int k = 0; k < w.length; k++) {
            double sum = 0, x = 0, y = 0;
            for (int j = 0; j < w[k].length; j++) {
                sum += w[k][j];
                x += w[k][j] * FEATURES.get(j).x();
                y += w[k][j] * FEATURES.get(j).y();
            }
            assertEquals(1, sum, TOL);
            assertEquals(pts[2 * k], x, TOL, "row " + k + " is the linear map of the feature points");
            assertEquals(pts[2 * k + 1], y, TOL);
        }
    }

    @Test
    void openContourEndsOnItsLastFeaturePoint() {
        Mesh m = GridMeshes.grid(4);
        MeshTopology t = MeshTopology.of(m);
        ContourPath p = ContourPath.throughVertices(m, t, new int[] {GridMeshes.id(4, 0, 0), GridMeshes.id(4, 0, 3)}, false);
        TextureContour tc = TextureContour.of(p);
        List<TexturePoint> f = List.of(new TexturePoint(0, 0), new TexturePoint(0, 30));
        double[] pts = tc.points(f);
        assertEquals(4, tc.size());
        assertEquals(10, pts[3], TOL);
        assertEquals(20, pts[5], TOL);
        assertEquals(30, pts[7], TOL);
    }

    @Test
    void featureContourOfTheDefaultProjectInterpolatesBetweenItsOwnTexturePoints() {
        org.facefit.project.Project p = org.facefit.project.Project.defaultProject();
        Mesh head = org.facefit.data.EmbeddedData.genericHead();
        MeshTopology topo = MeshTopology.of(head);
        FeatureContour eye = p.contour(FeatureContour.Name.LEFT_EYE).orElseThrow();
        ContourPath path = ContourPath.of(head, topo, eye, p.correspondences());
        TextureContour tc = TextureContour.of(path);
        double[] pts = tc.points(eye, p.correspondences());
        List<Correspondence> cs = eye.resolve(p.correspondences());
        for (int j = 0; j < cs.size(); j++) {
            int k = path.featureIndex(j);
            assertEquals(cs.get(j).mesh().vertex(), path.vertex(k), "feature point j sits on its own vertex");
            assertEquals(cs.get(j).texture().x(), pts[2 * k], TOL);
            assertEquals(cs.get(j).texture().y(), pts[2 * k + 1], TOL);
        }
    }
}
