package org.facefit.ui.doc;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.facefit.correspond.Correspondence;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.facefit.project.Project;
import org.junit.jupiter.api.Test;

/** What opening another mesh or texture does to a project's correspondences and references. */
class ProjectSourcesTest {
    /** One multiplication per coordinate. */
    static final double TOL_SCALE = 1e-12;
    /**
     * Loop subdivision moves the original vertices towards their neighbours' average (Loop's β rule):
     * on the generic head (mean edge about 0.03 dm) by far less than one edge, so a re-attached point
     * lands within this distance (dm) of where it was.
     */
    static final double MAX_REATTACH_MOVE = 0.03;

    @Test
    void sameHeadHasTheSameTopologyASubdividedOneDoesNot() {
        Mesh head = EmbeddedData.genericHead();
        assertTrue(ProjectSources.sameTopology(head, head.copy()));
        assertFalse(ProjectSources.sameTopology(head, Subdivision.loop(head, 1)));
    }

    @Test
    void texturePointsScaleWithTheTextureSize() {
        Project p = Project.defaultProject();
        Correspondence c = p.correspondences().get(0);
        ProjectSources.scaleTexturePoints(p, 2, 0.5);
        assertEquals(2 * c.texture().x(), p.correspondences().byId(c.id()).texture().x(), TOL_SCALE);
        assertEquals(0.5 * c.texture().y(), p.correspondences().byId(c.id()).texture().y(), TOL_SCALE);
        assertEquals(c.mesh(), p.correspondences().byId(c.id()).mesh());
        assertThrows(IllegalArgumentException.class, () -> ProjectSources.scaleTexturePoints(p, 0, 1));
    }

    @Test
    void reattachedPointsLandNearTheirOldPositions() {
        Project p = Project.defaultProject();
        Mesh head = EmbeddedData.genericHead(), sub = Subdivision.loop(head, 1);
        int n = p.correspondences().size();
        double[] a = new double[3], b = new double[3];
        java.util.List<Correspondence> before = p.correspondences().all();
        ProjectSources.reattachMeshPoints(p, head, sub);
        assertEquals(n, p.correspondences().size());
        for (Correspondence c : before) {
            Correspondence now = p.correspondences().byId(c.id());
            assertTrue(now.mesh().isVertex() && now.mesh().isValidFor(sub));
            assertEquals(c.texture(), now.texture(), "texture ends stay");
            c.mesh().position(head, a);
            now.mesh().position(sub, b);
            double d = Math.sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
            assertTrue(d < MAX_REATTACH_MOVE, "point " + c.id() + " moved " + d);
        }
    }

    @Test
    void clearingRemovesPointsContoursAndTemplates() {
        Project p = Project.defaultProject();
        p.setTemplate("mouth", org.facefit.project.TemplateSettings.openDefaults());
        ProjectSources.clearPoints(p);
        assertTrue(p.correspondences().isEmpty());
        assertTrue(p.contours().isEmpty());
        assertTrue(p.templates().isEmpty());
    }

    @Test
    void sourcesAreRelativeInsideTheProjectFolderElseAbsolute() {
        Project p = Project.empty();
        Path file = Path.of("/data/heads/alice.obj");
        assertEquals(file.toString(), ProjectSources.sourceFor(p, file), "untitled: absolute");
        p.setBaseDirectory(Path.of("/data"));
        assertEquals("heads/alice.obj", ProjectSources.sourceFor(p, file));
        assertEquals(Path.of("/data/heads/alice.obj"), p.resolve(ProjectSources.sourceFor(p, file)));
        p.setBaseDirectory(Path.of("/elsewhere"));
        assertEquals(file.toString(), ProjectSources.sourceFor(p, file));
    }
}
