package org.facefit.param.untangle;

import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.MappingSnapshot;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.project.Project;
import org.facefit.quality.MappingQuality;
import org.facefit.quality.MappingQualityMeter;

/** Throw-away experiment (not a test): untangle the default mapping with different pin sets. */
public final class UntangleExperiment {
    public static void main(String[] a) {
        boolean pinContours = a.length > 0 && a[0].equals("pin");
        MappingSession s = new MappingSession(Project.defaultProject(), EmbeddedData.genericHead(), 512, 512).untangle(false);
        s.solve();
        MappingSnapshot snap = s.snapshot();
        Mesh m = s.mesh();
        boolean[] pinned = new boolean[m.vertexCount()];
        for (int v : snap.featureVertices()) pinned[v] = true;
        for (int v : snap.contours().get(0).vertices()) pinned[v] = true;
        if (pinContours) for (MappingSnapshot.Contour c : snap.contours()) for (int v : c.vertices()) pinned[v] = true;
        MeshTopology topo = MeshTopology.of(m);
        for (int[] l : topo.boundaryLoops()) for (int v : l) pinned[v] = true;
        System.out.println("boundary loops " + topo.boundaryLoops().size());
        double[] uv = snap.uv().clone();
        double[] uv0 = snap.uv().clone();
        Untangler.Config cfg = a.length > 1 ? new Untangler.Config(Integer.parseInt(a[1]), Integer.parseInt(a[2]), 6, Integer.parseInt(a[3]), Integer.parseInt(a[4]), Double.parseDouble(a[5]), Double.parseDouble(a[6]), Integer.getInteger("pre", 1000)) : Untangler.DEFAULT;
        MappingQuality q0 = MappingQualityMeter.measure(m.positions(), m.triangles(), uv, snap.featureVertices(), controls(snap), 512, 512);
        System.out.println("before " + q0.summary());
        long t0 = System.nanoTime();
        Untangler u = Untangler.precompute(m.positions(), m.triangles(), pinned);
        Untangler.Result r = u.solve(uv, cfg);
        long t1 = System.nanoTime();
        System.out.println(cfg + "\n" + r + " " + (t1 - t0) / 1e6 + " ms");
        double moved = 0;
        for (MappingSnapshot.Contour c : snap.contours()) for (int v : c.vertices()) moved = Math.max(moved, Math.hypot((uv[2 * v] - uv0[2 * v]) * 512, (uv[2 * v + 1] - uv0[2 * v + 1]) * 512));
        System.out.println("max contour vertex move " + moved + " px");
        MappingQuality q1 = MappingQualityMeter.measure(m.positions(), m.triangles(), uv, snap.featureVertices(), controls(snap), 512, 512);
        System.out.println("after " + q1.summary());
        int[] rt = new int[3 * snap.regionTriangles().length];
        for (int k = 0; k < snap.regionTriangles().length; k++) System.arraycopy(m.triangles(), 3 * snap.regionTriangles()[k], rt, 3 * k, 3);
        System.out.println("face before " + MappingQualityMeter.measure(m.positions(), rt, uv0, snap.featureVertices(), controls(snap), 512, 512).summary());
        System.out.println("face after " + MappingQualityMeter.measure(m.positions(), rt, uv, snap.featureVertices(), controls(snap), 512, 512).summary());
    }

    static double[] controls(MappingSnapshot s) {
        double[] px = s.featureTexturePx();
        double[] c = new double[px.length];
        for (int k = 0; k < px.length / 2; k++) { c[2 * k] = px[2 * k] / 512; c[2 * k + 1] = 1 - px[2 * k + 1] / 512; }
        return c;
    }
}
