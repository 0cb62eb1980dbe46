package org.facefit.mapping;

import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;

/**
 * The embedded generic head wearing the embedded portrait through the embedded default project's
 * mapping (paper §4.3): what the scanner simulator measures when it is given no mesh of its own, so
 * that a classroom's simulated scan shows a face rather than the portrait through MakeHuman's
 * body-atlas UVs.
 */
public final class DefaultMapping {
    /** The embedded portrait's size in pixels (512×512, see the photo's PROVENANCE.md). */
    public static final int PORTRAIT_SIZE = 512;

    private DefaultMapping() {
    }

    /** A fresh copy of the generic head with per-vertex UVs from the default project's mapping. */
    public static Mesh texturedHead() {
        Mesh head = EmbeddedData.genericHead();
        new MappingSession(Project.defaultProject(), head, PORTRAIT_SIZE, PORTRAIT_SIZE).solve();
        return head;
    }
}
