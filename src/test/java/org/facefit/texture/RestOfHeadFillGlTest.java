package org.facefit.texture;

import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.data.EmbeddedData;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.render.Camera;
import org.facefit.render.OffscreenRenderer;
import org.facefit.render.SceneRenderer;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** The default project rendered (Mesa) from both sides: the white collar is gone after the fill. */
@Tag("gl")
class RestOfHeadFillGlTest {
    static final int SIZE = 240;
    /** "Collar white" as rendered (lit, so greyer than in the photo): every channel at least this bright … */
    static final int WHITE_MIN = 140;
    /** … and the channels within this of each other (neutral; the skin's spread is ≥ 40 on the portrait). */
    static final int WHITE_MAX_SPREAD = 20;
    /** After the fill at most this fraction of the collar-white pixels seen before is left. */
    static final double MAX_WHITE_LEFT = 0.05;

    static int whitePixels(InterleavedU8 img) {
        int n = 0;
        for (int p : Rgba.toArgb(img)) {
            int r = (p >>> 16) & 0xFF, g = (p >>> 8) & 0xFF, b = p & 0xFF;
            int lo = Math.min(r, Math.min(g, b)), hi = Math.max(r, Math.max(g, b));
            if (lo >= WHITE_MIN && hi - lo <= WHITE_MAX_SPREAD) n++;
        }
        return n;
    }

    @Test
    void sideViewsLoseTheCollar() throws IOException {
        Mesh mesh = EmbeddedData.genericHead();
        InterleavedU8 photo;
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            photo = ImageFiles.read(in, EmbeddedData.PHOTO_PNG);
        }
        MappingSession s = new MappingSession(Project.defaultProject(), mesh, photo.width, photo.height);
        s.solve(); // writes the UVs into the mesh
        InterleavedU8 filled = RestOfHeadFill.prepare(photo, mesh, s.snapshot(), RestOfHeadFill.Config.DEFAULT).texture();
        for (String view : new String[] {"left", "right"}) {
            // from the character's left (+x) and right (−x)
            Camera c = Camera.of(Camera.Preset.FRONT, Bounds.of(mesh)).angles(Math.toRadians(view.equals("left") ? 90 : -90), 0);
            InterleavedU8 before = OffscreenRenderer.render(mesh, photo, c, SceneRenderer.Mode.TEXTURED, false, SIZE, SIZE);
            InterleavedU8 after = OffscreenRenderer.render(mesh, filled, c, SceneRenderer.Mode.TEXTURED, false, SIZE, SIZE);
            int w0 = whitePixels(before), w1 = whitePixels(after);
            boolean ok = w0 > 0 && w1 <= MAX_WHITE_LEFT * w0;
            if (!ok) {
                Path dir = Path.of("target", "rest-of-head-fill");
                Files.createDirectories(dir);
                ImageFiles.writePng(before, dir.resolve(view + "-before.png"));
                ImageFiles.writePng(after, dir.resolve(view + "-after.png"));
            }
            assertTrue(w0 > 0, view + ": the photo's collar shows before the fill");
            assertTrue(ok, view + ": collar-white pixels " + w0 + " before, " + w1 + " after (renders in target/rest-of-head-fill)");
        }
    }
}
