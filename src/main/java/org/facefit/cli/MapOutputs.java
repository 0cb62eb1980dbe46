package org.facefit.cli;

import boofcv.struct.image.InterleavedU8;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.MappingSnapshot;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.facefit.render.Camera;
import org.facefit.render.GlUnavailableException;
import org.facefit.render.OffscreenRenderer;
import org.facefit.render.SceneRenderer;
import org.facefit.texture.HeadSegmentation;
import org.facefit.texture.OpeningCaps;
import org.facefit.texture.OpeningCoverage;
import org.facefit.texture.RestOfHeadFill;

/** What {@code ./facefit map} exports and renders from a solved mapping: the capped head, its texture and its views. */
final class MapOutputs {
    private MapOutputs() {
    }

    /** The mapped head with recessed caps behind its openings ({@link OpeningCaps}): what is exported and rendered. */
    static OpeningCaps.Result capped(MappingSession s, Mesh mesh) {
        return OpeningCaps.build(mesh, s.uvs(), OpeningCaps.faceVertices(mesh, s.snapshot().regionTriangles()));
    }

    /**
     * {@link #capped(MappingSession, Mesh)}; its counts, its coverage of the photo's openings ({@link OpeningCoverage})
     * and its time go into {@code m}.
     */
    static OpeningCaps.Result capped(MappingSession s, Mesh mesh, ObjectNode m) {
        long t0 = System.nanoTime();
        MappingSnapshot snap = s.snapshot();
        OpeningCaps.Plan plan = OpeningCaps.plan(mesh, OpeningCaps.faceVertices(mesh, snap.regionTriangles()));
        Mesh out = plan.newMesh();
        plan.update(mesh.positions(), snap.uv(), out);
        m.put("ms", (System.nanoTime() - t0) / 1e6);
        m.put("openings", plan.openings()).put("addedTriangles", plan.addedTriangles());
        long t1 = System.nanoTime();
        OpeningCoverage.Result c = OpeningCoverage.of(plan, out, snap.contours(), s.textureWidth(), s.textureHeight());
        putFinite(m, "eyeCoverage", c.eyes());
        putFinite(m, "mouthInteriorCoverage", c.mouth());
        m.put("coverageMs", (System.nanoTime() - t1) / 1e6);
        return new OpeningCaps.Result(out, plan.openings(), plan.addedTriangles());
    }

    /** A number, or null when it is not finite (JSON has no NaN). */
    private static void putFinite(ObjectNode m, String key, double v) {
        if (Double.isFinite(v)) m.put(key, v);
        else m.putNull(key);
    }

    /**
     * The texture the head is rendered and exported with: with mapping.fillOutside = auto the photo with the
     * unusable rest-of-head pixels filled ({@link RestOfHeadFill}), else the photo; the figures go into {@code m}.
     */
    static InterleavedU8 renderingTexture(MappingSession s, Mesh mesh, InterleavedU8 photo, ObjectNode m) {
        return renderingTexture(s, mesh, photo, m, null);
    }

    /**
     * As {@link #renderingTexture(MappingSession, Mesh, InterleavedU8, ObjectNode)}; with {@code maskPng} the
     * segmentation's background is also written there, tinted over the photo ({@link HeadSegmentation#overlay}).
     */
    static InterleavedU8 renderingTexture(MappingSession s, Mesh mesh, InterleavedU8 photo, ObjectNode m, Path maskPng) {
        if (!s.project().mapping().fillsOutside()) {
            m.put("filledPixels", 0);
            return photo;
        }
        long t0 = System.nanoTime();
        RestOfHeadFill.Result r = RestOfHeadFill.prepare(photo, mesh, s.snapshot(), RestOfHeadFill.Config.DEFAULT);
        m.put("ms", (System.nanoTime() - t0) / 1e6);
        m.put("restPixels", r.restPixels());
        m.put("filledPixels", r.filled());
        m.put("bledPixels", r.bled());
        m.put("usedPixels", r.usedPixels());
        m.put("backgroundTexelFraction", r.backgroundTexelFraction());
        if (maskPng != null && r.segmentation() != null) {
            try {
                ImageFiles.writePng(Rgba.fromArgb(photo.width, photo.height,
                        HeadSegmentation.overlay(Rgba.toArgb(photo), r.segmentation().background())), maskPng);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        m.put("segmentationBackgroundTexels", r.segmentationBackgroundUsed());
        if (r.segmentation() != null) {
            m.put("segmentationMs", r.segmentation().millis());
            m.put("backgroundPixels", r.segmentation().count());
            m.put("superpixels", r.segmentation().superpixels());
        }
        m.put("cutY", r.cutY());
        if (r.skin() != null) {
            m.putObject("skin").put("medianY", r.skin().medianY()).put("medianCb", r.skin().medianCb()).put("medianCr", r.skin().medianCr())
                    .put("sigmaY", r.skin().sigmaY()).put("sigmaCb", r.skin().sigmaCb()).put("sigmaCr", r.skin().sigmaCr());
        }
        return r.texture();
    }

    static boolean renders(Mesh mesh, InterleavedU8 texture, int[] size, Path dir, String prefix, PrintStream err) throws IOException {
        Map<Camera.Preset, String> views = new LinkedHashMap<>();
        views.put(Camera.Preset.FRONT, "front");
        views.put(Camera.Preset.LEFT_SIDE, "side");
        views.put(Camera.Preset.THREE_QUARTER, "three-quarter");
        try {
            for (Map.Entry<Camera.Preset, String> v : views.entrySet()) {
                Camera camera = Camera.of(v.getKey(), Bounds.of(mesh));
                InterleavedU8 img = OffscreenRenderer.render(mesh, texture, camera, SceneRenderer.Mode.TEXTURED, false, size[0], size[1]);
                ImageFiles.writePng(img, dir.resolve(prefix + v.getValue() + ".png"));
            }
            return true;
        } catch (GlUnavailableException e) {
            err.println("facefit map: no OpenGL (" + e.getMessage() + "); renders skipped, OBJ and metrics written");
            return false;
        }
    }
}
