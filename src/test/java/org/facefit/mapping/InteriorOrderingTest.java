package org.facefit.mapping;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.mesh.Subdivision;
import org.facefit.param.Parameterizer;
import org.facefit.param.WeightKind;
import org.facefit.project.Project;
import org.junit.jupiter.api.Test;

/** The interior constraints' system ordered by the flattening's elimination order gives the bumps of its own ordering. */
class InteriorOrderingTest {
    /** The two orderings factor the same matrix: the bumps agree to round-off, UV units. */
    static final double TOL_UV = 1e-12;

    @Test
    void theFlatteningsOrderGivesTheBumpsOfTheSystemsOwnOrdering() {
        Mesh mesh = Subdivision.loop(EmbeddedData.genericHead(), 1);
        Project project = Project.defaultProject();
        FaceLayout layout = FaceLayout.build(project, mesh, MeshTopology.of(mesh), new StageClock());
        assertTrue(layout.interiorPoints.size() > 1, "the default project has interior constraints");
        var ordering = Parameterizer.OrderingKind.NESTED_DISSECTION;
        WeightKind kind = WeightKind.ofProjectName(project.mapping().parameterization());
        int[][] order = new int[1][];
        new Parameterizer(ordering).weights(kind).orderingListener(o -> order[0] = o)
                .precompute(mesh.positions(), layout.flatteningRegion(mesh), layout.outer);
        assertNotNull(order[0], "the listener is called during the precompute");
        InteriorConstraints own = InteriorConstraints.precompute(mesh.positions(), layout.region, layout.contourLoops,
                layout.interiorPoints, kind, ordering);
        InteriorConstraints shared = InteriorConstraints.precompute(mesh.positions(), layout.region, layout.contourLoops,
                layout.interiorPoints, kind, ordering, () -> order[0]);
        int n = own.size();
        double[] targets = new double[2 * n];
        for (int c = 0; c < n; c++) { targets[2 * c] = 0.3 + 0.01 * c; targets[2 * c + 1] = 0.6 - 0.02 * c; }
        double[] a = new double[2 * mesh.vertexCount()], b = a.clone();
        own.apply(targets, 0, a);
        shared.apply(targets, 0, b);
        double moved = 0;
        for (int i = 0; i < a.length; i++) {
            assertEquals(a[i], b[i], TOL_UV, "coordinate " + i);
            moved = Math.max(moved, Math.abs(a[i]));
        }
        assertTrue(moved > 0.1, "the correction moves the map: " + moved);
    }
}
