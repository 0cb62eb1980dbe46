package org.facefit.param;

import java.util.Locale;

/**
 * Error of the windowed re-flatten ({@link LocalReflattener}) against the exact global one for the
 * {@link MouthDrag} at several subdivision levels and margins (figures for docs/benchmarks/reflatten.md).
 * Run: {@code java -cp target/test-classes:target/classes:<cp> org.facefit.param.ReflattenError [maxLevel]}.
 */
public final class ReflattenError {
    private ReflattenError() {}

    public static void main(String[] args) {
        int maxLevel = args.length > 0 ? Integer.parseInt(args[0]) : 2;
        int[] margins = {0, 2, 4, 8, 16, 32};
        for (int level = 0; level <= maxLevel; level++) {
            MouthDrag d = new MouthDrag(level);
            int nv = d.mesh.vertexCount();
            Parameterizer par = new Parameterizer();
            par.precompute(d.mesh.positions(), d.face, d.outer);
            double[] rest = new double[2 * nv];
            par.solve(d.circle, rest);
            double[] target = d.deform(1);
            Parameterizer fresh = new Parameterizer();
            fresh.precompute(target, d.face, d.outer);
            double[] exact = new double[2 * nv];
            fresh.solve(d.circle, exact);
            double[] tex = d.texturePoints();
            ContourInterpolation interpRest = ContourInterpolation.chordLength(d.mesh.positions(), d.loops, d.controlsOnLoops);
            ContourInterpolation interp = ContourInterpolation.chordLength(target, d.loops, d.controlsOnLoops);
            double[] exactTex = new double[2 * nv];
            BarycentricMapper.precompute(exact, d.face, d.loops, interp).map(tex, exactTex);
            System.out.printf(Locale.ROOT, "level %d: head %d V, face %d V, moved %d, drag moves flat UVs by %.2f px @512%n",
                    level, nv, d.face.vertices().length, d.moved.length, 512 * d.maxDifference(rest, exact));
            for (int margin : margins) {
                int mg = margin << level;
                if (margin > 0 && mg > 64) continue;
                Parameterizer p = new Parameterizer();
                p.precompute(d.mesh.positions(), d.face, d.outer);
                double[] flat = new double[2 * nv];
                p.solve(d.circle, flat);
                BarycentricMapper mapper = BarycentricMapper.precompute(flat, d.face, d.loops, interpRest);
                double[] texUV = new double[2 * nv];
                mapper.map(tex, texUV);
                LocalReflattener lr = new LocalReflattener(p);
                lr.precompute(d.moved, mg);
                int[] w = lr.windowVertices();
                // a drag in four steps
                for (int s = 1; s <= 4; s++) {
                    double[] pos = s == 4 ? target : d.deform(s / 4.0);
                    lr.solve(pos, d.circle, flat);
                }
                mapper.updateRows(w, flat, interp);
                mapper.mapRows(w, texUV);
                double fe = d.maxDifference(flat, exact), te = d.maxDifference(texUV, exactTex);
                System.out.printf(Locale.ROOT, "  margin %3d rings: window %6d unknowns, flat error %.4f px @512 (%.3f @4096), texture UV error %.4f px @512 (%.3f @4096), last step %s%n",
                        mg, lr.windowUnknowns(), 512 * fe, 4096 * fe, 512 * te, 4096 * te, lr.lastStep());
            }
        }
    }
}
