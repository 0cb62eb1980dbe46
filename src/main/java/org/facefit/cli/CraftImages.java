package org.facefit.cli;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.nio.file.Path;
import org.facefit.craft.FaceDistance;
import org.facefit.facespace.ReferenceModel;
import org.facefit.image.Draw;
import org.facefit.image.PixelFont;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.facefit.render.Camera;
import org.facefit.render.OffscreenRenderer;
import org.facefit.render.SceneRenderer;

/** before.png and after.png of {@code craft}: front, three-quarter and side views, framed alike. */
final class CraftImages {
    static final int CELL = 400;
    private static final Camera.Preset[] VIEWS = {Camera.Preset.FRONT, Camera.Preset.THREE_QUARTER, Camera.Preset.LEFT_SIDE};

    private CraftImages() {
    }

    /** Renders both faces (needs offscreen OpenGL: GlUnavailableException otherwise). */
    static void write(ReferenceModel ref, double[] before, double[] after, Path dir) throws IOException {
        Bounds frame = frame(ref, before);
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            r.scene().setMode(SceneRenderer.Mode.SHADED);
            ImageFiles.writePng(sheet(r, ref, before, frame, "before"), dir.resolve("before.png"));
            ImageFiles.writePng(sheet(r, ref, after, frame, "after"), dir.resolve("after.png"));
        }
    }

    /** The face regions' bounds on {@code positions}, widened by a quarter. */
    static Bounds frame(ReferenceModel ref, double[] positions) {
        int[] face = FaceDistance.faceVertices(ref);
        double[] pts = new double[3 * face.length];
        for (int i = 0; i < face.length; i++) System.arraycopy(positions, 3 * face[i], pts, 3 * i, 3);
        Bounds b = Bounds.of(pts);
        double m = 0.25 * Math.max(b.sizeX(), b.sizeY());
        return new Bounds(b.minX() - m, b.minY() - m, b.minZ() - m, b.maxX() + m, b.maxY() + m, b.maxZ() + m);
    }

    static InterleavedU8 sheet(OffscreenRenderer r, ReferenceModel ref, double[] positions, Bounds frame, String label) {
        InterleavedU8 sheet = Rgba.create(VIEWS.length * CELL, CELL);
        Mesh m = ref.mesh().copy();
        System.arraycopy(positions, 0, m.positions(), 0, positions.length);
        m.markPositionsChanged();
        r.scene().setMesh(m);
        for (int v = 0; v < VIEWS.length; v++) {
            InterleavedU8 cell = r.render(new Camera().preset(VIEWS[v]).fit(frame, CELL, CELL), CELL, CELL);
            Draw.paste(sheet, cell, v * CELL, 0);
        }
        Draw.fillRect(sheet, 0, 0, PixelFont.width(label, 2) + 12, PixelFont.HEIGHT * 2 + 10, 0xFFFFFF);
        PixelFont.draw(sheet, 6, 5, label, 2, 0x1A1A1A);
        return sheet;
    }
}
