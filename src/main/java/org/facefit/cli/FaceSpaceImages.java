package org.facefit.cli;

import boofcv.struct.image.InterleavedU8;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.facefit.anthropometry.AnthropometryReport;
import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.PcaSpace;
import org.facefit.facespace.ReferenceModel;
import org.facefit.facespace.VariancePlot;
import org.facefit.files.AtomicFiles;
import org.facefit.image.Draw;
import org.facefit.image.PixelFont;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.facefit.render.Camera;
import org.facefit.render.OffscreenRenderer;
import org.facefit.render.SceneRenderer;

/**
 * The files of {@code facespace info --out DIR}: the explained-variance plot, offscreen renders of
 * the mean and ±3σ of the first global modes (front and side) and of each region's first mode on
 * the mean face (framed on the region, blended into the face by {@link ReferenceModel#regionWeights}
 * so that it fades out at the region's border), and the anthropometry of the mean face as text and JSON.
 */
final class FaceSpaceImages {
    static final int CELL = 260, GLOBAL_MODES = 3, LABEL = 0x1A1A1A;
    static final double SIGMAS = 3;
    private static final Camera.Preset[] VIEWS = {Camera.Preset.FRONT, Camera.Preset.LEFT_SIDE};

    private final FaceSpace fs;
    private final ReferenceModel ref;
    private final Path dir;
    private final List<String> written = new ArrayList<>();

    FaceSpaceImages(FaceSpace fs, ReferenceModel ref, Path dir) {
        this.fs = fs;
        this.ref = ref;
        this.dir = dir;
    }

    /** The files written so far, in order. */
    List<String> written() {
        return written;
    }

    void writePlot() throws IOException {
        png("variance.png", VariancePlot.draw(fs));
    }

    void writeAnthropometry(AnthropometryReport report) throws IOException {
        Path txt = dir.resolve("mean-anthropometry.txt"), json = dir.resolve("mean-anthropometry.json");
        AtomicFiles.write(txt, report.toTable().getBytes(StandardCharsets.UTF_8), false);
        written.add(txt.toString());
        String j = report.toJson(new ObjectMapper()).toPrettyString() + System.lineSeparator();
        AtomicFiles.write(json, j.getBytes(StandardCharsets.UTF_8), false);
        written.add(json.toString());
    }

    /** Renders the mode sheets; needs an offscreen OpenGL context (GlUnavailableException otherwise). */
    void writeRenders() throws IOException {
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            r.scene().setMode(SceneRenderer.Mode.SHADED);
            png("modes-global.png", globalSheet(r));
            png("modes-regions.png", regionSheet(r));
        }
    }

    private InterleavedU8 globalSheet(OffscreenRenderer r) {
        PcaSpace g = fs.global();
        int modes = Math.min(GLOBAL_MODES, g.modeCount());
        InterleavedU8 sheet = sheet(3 * VIEWS.length, Math.max(1, modes));
        Bounds frame = Bounds.of(fs.meanFace());
        for (int m = 0; m < modes; m++) {
            for (int s = -1; s <= 1; s++) {
                double[] c = new double[m + 1];
                c[m] = s * SIGMAS * Math.sqrt(g.variance(m));
                double[] p = new double[3 * fs.vertexCount()];
                g.scatter(g.reconstruct(c), p);
                for (int v = 0; v < VIEWS.length; v++) {
                    InterleavedU8 cell = render(r, p, VIEWS[v], frame);
                    if (v == 0) label(cell, String.format(Locale.ROOT, "global m%d %s", m + 1, step(s)));
                    Draw.paste(sheet, cell, ((s + 1) * VIEWS.length + v) * CELL, m * CELL);
                }
            }
        }
        return sheet;
    }

    private InterleavedU8 regionSheet(OffscreenRenderer r) {
        FaceRegion[] regions = FaceRegion.values();
        InterleavedU8 sheet = sheet(3 * VIEWS.length, regions.length);
        double[] mean = fs.meanFace();
        for (int k = 0; k < regions.length; k++) {
            PcaSpace s = fs.region(regions[k]);
            double[] weights = ref.regionWeights(regions[k], s.vertices());
            Bounds frame = widened(Bounds.of(own(mean, ref.region(regions[k]))), 0.35);
            for (int t = -1; t <= 1; t++) {
                double[] p = mean.clone();
                if (s.modeCount() > 0) s.blend(s.reconstruct(new double[] {t * SIGMAS * Math.sqrt(s.variance(0))}), weights, p);
                for (int v = 0; v < VIEWS.length; v++) {
                    InterleavedU8 cell = render(r, p, VIEWS[v], frame);
                    if (v == 0) label(cell, regions[k].name().replace('_', ' ') + " m1 " + step(t));
                    Draw.paste(sheet, cell, ((t + 1) * VIEWS.length + v) * CELL, k * CELL);
                }
            }
        }
        return sheet;
    }

    private InterleavedU8 render(OffscreenRenderer r, double[] positions, Camera.Preset view, Bounds frame) {
        Mesh m = ref.mesh().copy();
        System.arraycopy(positions, 0, m.positions(), 0, positions.length);
        m.markPositionsChanged();
        r.scene().setMesh(m);
        return r.render(new Camera().preset(view).fit(frame, CELL, CELL), CELL, CELL);
    }

    private static InterleavedU8 sheet(int columns, int rows) {
        InterleavedU8 img = Rgba.create(columns * CELL, rows * CELL);
        Draw.fillRect(img, 0, 0, img.width, img.height, 0xFFFFFF);
        return img;
    }

    /** The flat positions of the given vertices. */
    private static double[] own(double[] positions, int[] vertices) {
        double[] p = new double[3 * vertices.length];
        for (int i = 0; i < vertices.length; i++) System.arraycopy(positions, 3 * vertices[i], p, 3 * i, 3);
        return p;
    }

    private static Bounds widened(Bounds b, double share) {
        double m = share * Math.max(b.sizeX(), Math.max(b.sizeY(), b.sizeZ()));
        return new Bounds(b.minX() - m, b.minY() - m, b.minZ() - m, b.maxX() + m, b.maxY() + m, b.maxZ() + m);
    }

    private static String step(int s) {
        return s == 0 ? "mean" : (s < 0 ? "-" : "+") + (int) SIGMAS + " sd";
    }

    private static void label(InterleavedU8 cell, String text) {
        Draw.fillRect(cell, 0, 0, PixelFont.width(text, 2) + 12, PixelFont.HEIGHT * 2 + 10, 0xFFFFFF);
        PixelFont.draw(cell, 6, 5, text, 2, LABEL);
    }

    private void png(String name, InterleavedU8 img) throws IOException {
        Path f = dir.resolve(name);
        ImageFiles.writePng(img, f);
        written.add(f.toString());
    }
}
