package org.facefit.tools;

import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.MappingSnapshot;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.mesh.Subdivision;
import org.facefit.param.untangle.Untangler;
import org.facefit.project.Project;

/**
 * Tool (not a test): cold untangle of the default project's linear map per Loop level (args), L-BFGS vs
 * Newton (-Dmethod=). The tool's own -D options (rings, inner, settled, newtonMax, sigma, polish,
 * fallbackInner; lrings, louter, linner, lpre) change single {@link Untangler.Config} settings.
 */
public final class UntangleTiming {
    public static void main(String[] a) {
        String which = System.getProperty("method", "both");
        for (String l : a) {
            int k = Integer.parseInt(l);
            Mesh mesh = Subdivision.loop(EmbeddedData.genericHead(), k);
            MappingSession s = new MappingSession(Project.defaultProject(), mesh, 512, 512).untangle(false);
            s.solve();
            double[] linear = s.linearUvs();
            MappingSnapshot snap = s.snapshot();
            boolean[] pin = new boolean[mesh.vertexCount()];
            for (int v : snap.featureVertices()) pin[v] = true;
            for (MappingSnapshot.Contour c : snap.contours()) for (int v : c.vertices()) pin[v] = true;
            for (int[] loop : MeshTopology.of(mesh).boundaryLoops()) for (int v : loop) pin[v] = true;
            Untangler.Config d = Untangler.NEWTON;
            Untangler.Config newton = d.withInitialRings(Integer.getInteger("rings", d.initialRings())).withMaxInner(Integer.getInteger("inner", d.maxInner()))
                    .withSettled(Double.parseDouble(System.getProperty("settled", "" + d.settled())))
                    .withNewtonMaxFree(Integer.getInteger("newtonMax", d.newtonMaxFree())).withNewtonSigmaFloor(Double.parseDouble(System.getProperty("sigma", "" + d.newtonSigmaFloor())))
                    .withPolishSteps(Integer.getInteger("polish", d.polishSteps())).withFallbackInner(Integer.getInteger("fallbackInner", d.fallbackInner()));
            Untangler.Config lb = Untangler.DEFAULT;
            Untangler.Config lbfgs = lb.withInitialRings(Integer.getInteger("lrings", lb.initialRings())).withMaxOuter(Integer.getInteger("louter", lb.maxOuter()))
                    .withMaxInner(Integer.getInteger("linner", lb.maxInner())).withPreconditionAbove(Integer.getInteger("lpre", lb.preconditionAbove()));
            for (Untangler.Config cfg : new Untangler.Config[] {lbfgs, newton}) {
                if (!which.equals("both") && !which.equalsIgnoreCase(cfg.method().name())) continue;
                for (int rep = 0; rep < Integer.getInteger("reps", 2); rep++) {
                    double[] uv = linear.clone();
                    long t0 = System.nanoTime();
                    Untangler.Result r = Untangler.precompute(mesh.positions(), mesh.triangles(), pin).solve(uv, cfg);
                    System.out.println(org.facefit.param.untangle.Untangler.profile());
                    System.out.printf("level %d %s: %.1f ms %s%n", k, cfg.method(), (System.nanoTime() - t0) / 1e6, r);
                }
            }
        }
    }
}
