package org.facefit.tools;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.facefit.anthropometry.AnthropometryTable;
import org.facefit.anthropometry.ConstraintSet;
import org.facefit.anthropometry.SourceSet;
import org.facefit.craft.CraftOptions;
import org.facefit.craft.CraftSession;
import org.facefit.craft.FaceDistance;
import org.facefit.craft.PullMode;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.FaceSpaces;
import org.facefit.facespace.ReferenceModel;

/**
 * Writes examples/craft/toward-sample-SEED.json: at most 20 pulls that bring the standard face
 * towards the face space's sample SEED, as a user would who compares the face with a photo of the
 * target. Greedy: each pull grabs the candidate handle (every third point of each contour curve, and
 * every landmark as pulling anywhere) whose pull, by the target's offset at that point, lowers the
 * mean vertex distance most (each candidate is tried on a copy), in global mode with FAE.
 * Run: {@code java -cp target/test-classes:target/facefit.jar org.facefit.tools.CraftTowardSample SEED [PULLS]}.
 */
public final class CraftTowardSample {
    record Candidate(ContourCurve curve, int point, int vertex) {
    }

    public static void main(String[] args) throws Exception {
        long seed = Long.parseLong(args[0]);
        int pulls = args.length > 1 ? Integer.parseInt(args[1]) : 20;
        ReferenceModel ref = ReferenceModel.embedded();
        FaceSpace space = FaceSpaces.defaultSpace();
        ConstraintSet norms = AnthropometryTable.embedded().constraintSet(SourceSet.WEINBERG_2016, "F");
        double[] target = space.sample(seed);
        List<Candidate> cands = new ArrayList<>();
        for (ContourCurve c : ContourCurve.values()) {
            int[] chain = ref.curve(c);
            for (int i = 0; i < chain.length; i += 3) cands.add(new Candidate(c, i, chain[i]));
        }
        for (int v : ref.landmarks().values()) cands.add(new Candidate(null, -1, v));
        CraftSession s = new CraftSession(ref, space, norms, CraftOptions.defaults());
        StringBuilder json = new StringBuilder();
        json.append("{\"format\": \"facefit-craft-script\", \"version\": 1, \"mode\": \"global\", \"steps\": 4,\n");
        json.append(" \"comment\": \"").append(pulls).append(" pulls from the standard face towards face-space sample ").append(seed)
                .append(" (./facefit craft --script this --target-sample ").append(seed)
                .append("); written by org.facefit.tools.CraftTowardSample\",\n");
        json.append(" \"pulls\": [\n");
        System.out.printf(Locale.ROOT, "start: %.3f mm%n", 100 * FaceDistance.mean(s.positions(), target));
        for (int k = 0; k < pulls; k++) {
            double[] cur = s.positions();
            double best = FaceDistance.mean(cur, target);
            Candidate pick = null;
            double[] move = null;
            for (Candidate c : cands) {
                double[] d = new double[3];
                for (int q = 0; q < 3; q++) d[q] = Math.round((target[3 * c.vertex() + q] - cur[3 * c.vertex() + q]) * 1e4) / 1e4;
                if (Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) < 1e-3) continue;
                apply(s, c, d);
                double m = FaceDistance.mean(s.positions(), target);
                s.undo();
                if (m < best) {
                    best = m;
                    pick = c;
                    move = d;
                }
            }
            if (pick == null) break;
            apply(s, pick, move);
            System.out.printf(Locale.ROOT, "pull %d: %s → %.3f mm%n", k + 1, pick, 100 * best);
            if (k > 0) json.append(",\n");
            String mv = String.format(Locale.ROOT, "[%.2f, %.2f, %.2f]", move[0] * 100, move[1] * 100, move[2] * 100);
            if (pick.curve() != null) json.append("  {\"curve\": \"").append(pick.curve()).append("\", \"point\": ").append(pick.point());
            else json.append("  {\"vertex\": ").append(pick.vertex());
            json.append(", \"move_mm\": ").append(mv).append('}');
        }
        json.append("\n ]}\n");
        Path out = Path.of("examples", "craft", "toward-sample-" + seed + ".json");
        Files.createDirectories(out.getParent());
        Files.writeString(out, json.toString(), StandardCharsets.UTF_8);
        System.out.println("wrote " + out);
    }

    private static void apply(CraftSession s, Candidate c, double[] d) {
        if (c.curve() != null) s.beginCurvePull(c.curve(), c.point(), PullMode.GLOBAL);
        else s.beginVertexPull(c.vertex(), PullMode.GLOBAL);
        for (int k = 1; k <= 4; k++) s.drag(d[0] * k / 4, d[1] * k / 4, d[2] * k / 4);
        s.endPull();
    }
}
