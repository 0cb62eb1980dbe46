package org.facefit.texture;

import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.nio.file.Path;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.TexturePoint;
import org.facefit.data.EmbeddedData;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.MappingSnapshot;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.junit.jupiter.api.Test;

/**
 * The hair copies on the example project (grey-white hair on a cream ceiling): the cap shows hair, and the used
 * texels carry at most the bound of the independent check's background, since a copy source must be person for both
 * the segmentation and {@link BackgroundCheck}.
 */
class HairCopySourcesTest {
    /** At most this share of the used texels is the photo's background, by {@link BackgroundCheck} (0.5 %). */
    static final double MAX_BACKGROUND_TEXELS = 0.005;
    /**
     * At least this share of the filled pixels on the cap is textured like hair ({@link HairFill#evidence}): copies of
     * strands, where a membrane fill is as smooth as skin (measured: 0.26 with the hair copies, 0.11 with the
     * membrane fill alone, whose textured pixels are the camera's and the mirror's copies of the photo).
     */
    static final double MIN_TEXTURED_CAP = 0.2;

    /** The photo reduced as {@code map} reduces it (to at most its 2048-pixel texture side, by a power of two). */
    static final int MAP_TEXTURE_SIDE = 2048;

    @Test
    void crownIsHairAndNoBackgroundIsCopied() throws Exception {
        Project p = ProjectIO.read(Path.of("examples/biden_whitehouse_pd.facefit.json"));
        ImageFiles.Fitted fit = ImageFiles.readToFit(p.resolve(p.textureSource()), MAP_TEXTURE_SIDE);
        InterleavedU8 photo = fit.image();
        double sx = (double) photo.width / fit.fileWidth(), sy = (double) photo.height / fit.fileHeight();
        for (Correspondence c : p.correspondences().all()) {
            TexturePoint q = c.texture();
            p.correspondences().moveTexturePoint(c.id(), new TexturePoint(q.x() * sx, q.y() * sy));
        }
        Mesh mesh = EmbeddedData.genericHead();
        MappingSession s = new MappingSession(p, mesh, photo.width, photo.height);
        s.solve();
        s.settle();
        MappingSnapshot snap = s.snapshot();
        RestOfHeadFill.Result r = RestOfHeadFill.prepare(photo, mesh, snap, RestOfHeadFill.Config.DEFAULT);

        int w = photo.width, h = photo.height;
        boolean[] faceCovered = new boolean[w * h];
        for (int f : snap.regionTriangles()) {
            UvRaster.triangle(snap.uv(), mesh.triangles(), f, w, h, (x, y, b0, b1, b2) -> faceCovered[y * w + x] = true);
        }
        HairFill.Evidence e = HairFill.evidence(Rgba.toArgb(r.texture()), w, h, faceCovered);
        int n = 0, textured = 0;
        for (int i = 0; i < w * h; i++) {
            if (!r.filledMask()[i] || !e.cap()[i]) continue;
            n++;
            if (e.textured()[i]) textured++;
        }
        assertTrue(n > 1000, "the fill reaches the cap: " + n + " pixels");
        double share = textured / (double) n;
        System.out.printf("hair copies: backgroundTexelFraction %.5f, textured cap fill %.3f of %d pixels%n",
                r.backgroundTexelFraction(), share, n);
        assertTrue(r.backgroundTexelFraction() <= MAX_BACKGROUND_TEXELS, "backgroundTexelFraction " + r.backgroundTexelFraction());
        assertTrue(share >= MIN_TEXTURED_CAP, "filled cap pixels textured like hair: " + share + " of " + n);
    }
}
