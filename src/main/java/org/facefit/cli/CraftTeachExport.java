package org.facefit.cli;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.facefit.craft.AnthropometricTargets;
import org.facefit.craft.PullMode;
import org.facefit.craft.PullStages;
import org.facefit.facespace.ReferenceModel;
import org.facefit.files.AtomicFiles;
import org.facefit.image.Draw;
import org.facefit.image.PixelFont;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Bounds;
import org.facefit.render.Camera;
import org.facefit.render.OffscreenRenderer;
import org.facefit.render.SceneRenderer;

/**
 * {@code craft --teach DIR}: the stages of the script's first pull (second paper §3) as CSV tables
 * and one picture of the result in every mode: teach-craft-1-roi.csv (the region of interest, its
 * fixed ring), -2-soi.csv (the C1 vertices, peeling weight, targets), -3-fae.csv (the FAE terms of
 * Eq. 1 and their targets), -4-modes.csv (per mode: the grabbed vertex's position and the largest
 * change), -4-modes.png (the face in each mode, three-quarter view).
 */
final class CraftTeachExport {
    private CraftTeachExport() {
    }

    static void write(PullStages st, ReferenceModel ref, Path dir, boolean render) throws IOException {
        Files.createDirectories(dir);
        StringBuilder roi = new StringBuilder("vertex,fixed\n");
        java.util.Set<Integer> fixed = new java.util.HashSet<>();
        for (int v : st.roiFixed()) fixed.add(v);
        for (int v : st.roi()) roi.append(v).append(',').append(fixed.contains(v) ? 1 : 0).append('\n');
        csv(dir, "teach-craft-1-roi.csv", roi);
        StringBuilder soi = new StringBuilder("vertex,peel_weight,target_x,target_y,target_z\n");
        double[] t = st.targets();
        for (int i = 0; i < st.constrained().length; i++) {
            soi.append(String.format(Locale.ROOT, "%d,%.6f,%.6f,%.6f,%.6f%n", st.constrained()[i], st.peel()[i], t[3 * i], t[3 * i + 1],
                    t[3 * i + 2]));
        }
        csv(dir, "teach-craft-2-soi.csv", soi);
        StringBuilder fae = new StringBuilder("proportion,landmark,vertex,co_vertex,norm,relative_weight,target_x,target_y,target_z\n");
        double[] ft = st.faeTargets();
        for (int k = 0; k < st.faeTerms().size(); k++) {
            AnthropometricTargets.Term term = st.faeTerms().get(k);
            fae.append(String.format(Locale.ROOT, "%s,%s,%d,%d,%.4f,%.4f,%.6f,%.6f,%.6f%n", term.proportion(), term.landmark(),
                    term.vertex(), term.coVertex(), term.norm(), term.relativeWeight(), ft[3 * k], ft[3 * k + 1], ft[3 * k + 2]));
        }
        csv(dir, "teach-craft-3-fae.csv", fae);
        StringBuilder modes = new StringBuilder("mode,grabbed_x,grabbed_y,grabbed_z,largest_change_mm\n");
        int g = st.handle().vertex();
        for (var e : st.byMode().entrySet()) {
            double[] p = e.getValue(), b = st.before();
            double worst = 0;
            for (int v = 0; v < p.length / 3; v++) {
                double dx = p[3 * v] - b[3 * v], dy = p[3 * v + 1] - b[3 * v + 1], dz = p[3 * v + 2] - b[3 * v + 2];
                worst = Math.max(worst, Math.sqrt(dx * dx + dy * dy + dz * dz));
            }
            modes.append(String.format(Locale.ROOT, "%s,%.6f,%.6f,%.6f,%.3f%n", e.getKey().id(), p[3 * g], p[3 * g + 1], p[3 * g + 2],
                    worst * CraftCommand.MM_PER_UNIT));
        }
        csv(dir, "teach-craft-4-modes.csv", modes);
        if (render) ImageFiles.writePng(modesSheet(st, ref), dir.resolve("teach-craft-4-modes.png"));
    }

    private static InterleavedU8 modesSheet(PullStages st, ReferenceModel ref) {
        int cell = CraftImages.CELL;
        InterleavedU8 sheet = Rgba.create((st.byMode().size() + 1) * cell, cell);
        Bounds frame = CraftImages.frame(ref, st.before());
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            r.scene().setMode(SceneRenderer.Mode.SHADED);
            int k = 0;
            paste(r, ref, st.before(), frame, sheet, k++, "before");
            for (PullMode m : st.byMode().keySet()) paste(r, ref, st.byMode().get(m), frame, sheet, k++, m.id());
        }
        return sheet;
    }

    private static void paste(OffscreenRenderer r, ReferenceModel ref, double[] p, Bounds frame, InterleavedU8 sheet, int k, String label) {
        int cell = CraftImages.CELL;
        org.facefit.mesh.Mesh m = ref.mesh().copy();
        System.arraycopy(p, 0, m.positions(), 0, p.length);
        m.markPositionsChanged();
        r.scene().setMesh(m);
        InterleavedU8 img = r.render(new Camera().preset(Camera.Preset.THREE_QUARTER).fit(frame, cell, cell), cell, cell);
        Draw.fillRect(img, 0, 0, PixelFont.width(label, 2) + 12, PixelFont.HEIGHT * 2 + 10, 0xFFFFFF);
        PixelFont.draw(img, 6, 5, label, 2, 0x1A1A1A);
        Draw.paste(sheet, img, k * cell, 0);
    }

    private static void csv(Path dir, String name, StringBuilder text) throws IOException {
        AtomicFiles.write(dir.resolve(name), text.toString().getBytes(StandardCharsets.UTF_8), false);
    }
}
