package org.facefit.param.untangle;

import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Subdivision;
import org.facefit.project.Project;

/** Tool (not a test): the session's untangle stage on the default project at Loop subdivision levels (args). */
public final class UntangleLevels {
    public static void main(String[] a) {
        for (String l : a) {
            int k = Integer.parseInt(l);
            MappingSession s = new MappingSession(Project.defaultProject(), Subdivision.loop(EmbeddedData.genericHead(), k), 512, 512);
            s.solve();
            System.out.println("level " + k + ": " + s.mesh().vertexCount() + " vertices; untangle " + s.timingsNanos().get(MappingSession.Stage.UNTANGLE) / 1e6 + " ms; " + s.untangleResult());
            System.out.println("  whole: " + s.quality().summary() + "\n  face: " + s.faceQuality().summary());
            s.untangle(false);
            System.out.println("  linear whole: " + s.quality().summary() + "\n  linear face: " + s.faceQuality().summary());
        }
    }
}
