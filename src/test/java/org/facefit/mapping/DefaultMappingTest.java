package org.facefit.mapping;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.correspond.Correspondence;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.junit.jupiter.api.Test;

/** The head the scanner simulator measures by default wears the portrait where the project says. */
class DefaultMappingTest {
    /** Issue 3's bound for feature points, in texture pixels. */
    private static final double FEATURE_TOLERANCE_PX = 0.5;

    @Test
    void everyVertexFeaturePointLandsOnItsTexturePoint() {
        Mesh head = DefaultMapping.texturedHead();
        assertTrue(head.hasTexCoords());
        assertArrayEquals(head.triangles(), head.triangleTexCoords(), "per-vertex UVs");
        int checked = 0;
        for (Correspondence c : Project.defaultProject().correspondences().all()) {
            if (!c.mesh().isVertex()) continue;
            int v = c.mesh().vertex();
            double x = head.texCoords()[2 * v] * DefaultMapping.PORTRAIT_SIZE;
            double y = (1 - head.texCoords()[2 * v + 1]) * DefaultMapping.PORTRAIT_SIZE;
            assertEquals(c.texture().x(), x, FEATURE_TOLERANCE_PX, "x of correspondence " + c.id());
            assertEquals(c.texture().y(), y, FEATURE_TOLERANCE_PX, "y of correspondence " + c.id());
            checked++;
        }
        assertTrue(checked >= 40, "the default project has vertex feature points on four contours, checked " + checked);
    }
}
