package org.facefit.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.io.InputStream;
import org.facefit.data.EmbeddedData;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.MappingSnapshot;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** The fill on the embedded default project: the jaw and neck stop showing the collar and the suit. */
class RestOfHeadFillDefaultProjectTest {
    /**
     * After the fill at least 90 % of the rest-of-head vertices below the mouth sample a colour within the
     * skin statistics (the rule's own chroma and luma bounds). Not 100 %: a vertex next to the face guard
     * samples guard pixels bilinearly, which the fill must not change, and the fill's colour is an average
     * of its sources, not a skin sample.
     */
    static final double MIN_SKIN_FRACTION_AFTER = 0.9;

    static Mesh mesh;
    static InterleavedU8 photo;
    static MappingSnapshot snap;
    static RestOfHeadFill.Result result;

    @BeforeAll
    static void map() throws IOException {
        mesh = EmbeddedData.genericHead();
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            photo = ImageFiles.read(in, EmbeddedData.PHOTO_PNG);
        }
        MappingSession s = new MappingSession(Project.defaultProject(), mesh, photo.width, photo.height);
        s.solve();
        snap = s.snapshot();
        result = RestOfHeadFill.prepare(photo, mesh, snap, RestOfHeadFill.Config.DEFAULT);
    }

    /** Fraction of the rest-of-head vertices below the cut whose texture sample is within the skin statistics. */
    static double skinFraction(InterleavedU8 texture) {
        boolean[] face = new boolean[mesh.vertexCount()];
        int[] t = mesh.triangles();
        for (int f : snap.regionTriangles()) for (int c = 0; c < 3; c++) face[t[3 * f + c]] = true;
        SkinStatistics skin = result.skin();
        double[] uv = snap.uv();
        int n = 0, ok = 0;
        for (int v = 0; v < mesh.vertexCount(); v++) {
            if (face[v] || mesh.y(v) >= result.cutY()) continue;
            n++;
            int c = Rgba.sampleUv(texture, uv[2 * v], uv[2 * v + 1]);
            if (skin.chromaDistance(c) <= RestOfHeadFill.MAX_CHROMA_DISTANCE && skin.lumaDistance(c) <= RestOfHeadFill.MAX_LUMA_DISTANCE) ok++;
        }
        assertTrue(n > 100, "the head has a jaw and a neck below the mouth: " + n + " vertices");
        return ok / (double) n;
    }

    @Test
    void jawAndNeckSampleSkinAfterTheFillAndDidNotBefore() {
        double before = skinFraction(photo), after = skinFraction(result.texture());
        assertTrue(before < MIN_SKIN_FRACTION_AFTER, "before the fill the collar and suit show: " + before);
        assertTrue(after >= MIN_SKIN_FRACTION_AFTER, "after the fill: " + after + " (before " + before + ")");
        assertTrue(after > before);
    }

    @Test
    void facePixelsAreBitIdentical() {
        int w = photo.width, h = photo.height;
        int[] checked = {0};
        for (int f : snap.regionTriangles()) {
            UvRaster.triangle(snap.uv(), mesh.triangles(), f, w, h, (x, y, b0, b1, b2) -> {
                assertEquals(Rgba.get(photo, x, y), Rgba.get(result.texture(), x, y), "face pixel " + x + "," + y);
                checked[0]++;
            });
        }
        assertTrue(checked[0] > 1000, "the face covers pixels: " + checked[0]);
        // and every pixel the fill did not mark is the photo's
        int[] photoPx = Rgba.toArgb(photo), texturePx = Rgba.toArgb(result.texture());
        for (int i = 0; i < w * h; i++) if (!result.filledMask()[i]) assertEquals(photoPx[i], texturePx[i]);
    }

    @Test
    void theCutIsTheLowerLip() {
        double min = Double.POSITIVE_INFINITY;
        for (MappingSnapshot.Contour c : snap.contours()) {
            if (!c.name().startsWith("MOUTH")) continue;
            for (int v : c.vertices()) min = Math.min(min, mesh.y(v));
        }
        assertEquals(min, result.cutY(), 0.0);
        assertTrue(result.filled() > 0);
    }
}
