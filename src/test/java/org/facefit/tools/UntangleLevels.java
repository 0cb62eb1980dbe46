package org.facefit.tools;

import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Subdivision;
import org.facefit.param.untangle.Untangler;
import org.facefit.project.Project;

/** Tool (not a test): the session's untangle stage on the default project at Loop subdivision levels (args). */
public final class UntangleLevels {
    public static void main(String[] a) {
        for (String l : a) {
            int k = Integer.parseInt(l);
            MappingSession s = new MappingSession(Project.defaultProject(), Subdivision.loop(EmbeddedData.genericHead(), k), 512, 512);
            if (Boolean.getBoolean("pre")) s.untangle(false);
            s.solve();
            if (Boolean.getBoolean("pre")) {
                org.facefit.mapping.MappingSnapshot snap = s.snapshot();
                boolean[] pin = new boolean[s.mesh().vertexCount()];
                for (int v : snap.featureVertices()) pin[v] = true;
                for (org.facefit.mapping.MappingSnapshot.Contour c : snap.contours()) for (int v : c.vertices()) pin[v] = true;
                for (int[] loop : org.facefit.mesh.MeshTopology.of(s.mesh()).boundaryLoops()) for (int v : loop) pin[v] = true;
                double[] uv = s.linearUvs();
                Untangler.Config d = Untangler.DEFAULT;
                long t0 = System.nanoTime();
                Untangler.Result r = Untangler.precompute(s.mesh().positions(), s.mesh().triangles(), pin).solve(uv, d.withPreconditionAbove(0));
                System.out.println("preconditioned level " + k + ": " + (System.nanoTime() - t0) / 1e6 + " ms " + r);
                continue;
            }
            System.out.println("level " + k + ": " + s.mesh().vertexCount() + " vertices; untangle " + s.timingsNanos().get(MappingSession.Stage.UNTANGLE) / 1e6 + " ms; " + s.untangleResult());
            System.out.println("  whole: " + s.quality().summary() + "\n  face: " + s.faceQuality().summary());
            s.untangle(false);
            System.out.println("  linear whole: " + s.quality().summary() + "\n  linear face: " + s.faceQuality().summary());
        }
    }
}
