package org.facefit.ui.edit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.LinkedHashMap;
import java.util.Map;
import org.facefit.correspond.Correspondence;
import org.facefit.project.Project;
import org.junit.jupiter.api.Test;

/** The anchor triangle carries points by the affine map of its corners. */
class AnchorTriangleTest {
    static final double TOL = 1e-9;

    @Test
    void pointsFollowTheAffineMapOfTheAnchors() {
        double[] a = {10, 20, 60, 25, 35, 80};
        // b = A a + t with A = [[1.2, -0.3], [0.25, 0.9]], t = (7, -4): a rotation, scale and shear together.
        double[] b = new double[6];
        for (int k = 0; k < 3; k++) {
            b[2 * k] = 1.2 * a[2 * k] - 0.3 * a[2 * k + 1] + 7;
            b[2 * k + 1] = 0.25 * a[2 * k] + 0.9 * a[2 * k + 1] - 4;
        }
        Map<Integer, double[]> from = new LinkedHashMap<>(), to = new LinkedHashMap<>();
        from.put(1, new double[] {33, 41});
        from.put(2, new double[] {-5, 100});
        from.put(3, new double[] {60, 25});
        AnchorTriangle.carry(a, b, from, to);
        for (Map.Entry<Integer, double[]> e : from.entrySet()) {
            double x = e.getValue()[0], y = e.getValue()[1];
            assertEquals(1.2 * x - 0.3 * y + 7, to.get(e.getKey())[0], TOL, "point " + e.getKey());
            assertEquals(0.25 * x + 0.9 * y - 4, to.get(e.getKey())[1], TOL, "point " + e.getKey());
        }
    }

    @Test
    void anchorsOnALineAreRefused() {
        double[] line = {0, 0, 1, 1, 2, 2};
        assertEquals(0, AnchorTriangle.shape(line), TOL);
        assertThrows(IllegalArgumentException.class,
                () -> AnchorTriangle.carry(line, line, Map.of(1, new double[] {0, 1}), new LinkedHashMap<>()));
    }

    @Test
    void defaultAnchorsAreTheEyesAndTheMouthOfTheDefaultProject() {
        Project p = Project.defaultProject();
        double[] a = AnchorTriangle.defaultAnchors(p.correspondences(), p.contours(),
                p.correspondences().all().stream().map(Correspondence::id).toList());
        assertTrue(AnchorTriangle.shape(a) > 0.3, "a well-shaped triangle: " + AnchorTriangle.shape(a));
        assertTrue(a[5] > a[1] && a[5] > a[3], "the mouth (third) is below both eyes in the photo");
    }
}
