package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.nio.file.Path;
import org.facefit.image.Rgba;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.MappingSnapshot;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshReadResult;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.facefit.render.Camera;
import org.facefit.render.OffscreenRenderer;
import org.facefit.render.SceneRenderer;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.joml.Vector3f;

/**
 * The iris in the front render of a project's mapped head ({@code render}'s default: {@link MappedHead}, the caps
 * behind the openings) against the photo's iris: the mean luma of a disc of {@link #DISC} eye widths at the
 * centre of each eye's texture contour (the project's eye points), in the photo and at the same photo point
 * seen on the rendered cap, must differ by at most {@link #MAX_LUMA_DIFFERENCE} levels. Without caps the
 * render showed the background (40–100 levels lighter).
 */
@Tag("gl")
class IrisRenderGlTest {
    /** The bound on the iris's luminance difference (8-bit levels). */
    static final double MAX_LUMA_DIFFERENCE = 35;
    /** Disc radius in eye widths: well inside an iris, whose diameter is about 0.4 of the eye's width. */
    static final double DISC = 0.12;
    static final int SIZE = 800;

    @ParameterizedTest
    @ValueSource(strings = {"default", "examples/biden_whitehouse_pd.facefit.json"})
    void renderedIrisIsThePhotosIris(String which) throws Exception {
        Path file = which.equals("default") ? null : Path.of(which);
        MeshReadResult head = MappedHead.of(file);
        Mesh capped = head.mesh();
        InterleavedU8 texture = head.texture();
        Project p = file == null ? Project.defaultProject() : read(file);
        InterleavedU8 photo = ProjectSources.loadTexture(p);
        Mesh plain = ProjectSources.loadMesh(p);
        MappingSession s = new MappingSession(p, plain, photo.width, photo.height);
        s.solve();
        Camera camera = Camera.of(Camera.Preset.FRONT, Bounds.of(capped));
        InterleavedU8 render = OffscreenRenderer.render(capped, texture, camera, SceneRenderer.Mode.TEXTURED, false, SIZE, SIZE);
        for (MappingSnapshot.Contour c : s.snapshot().contours()) {
            if (!c.name().equals("LEFT_EYE") && !c.name().equals("RIGHT_EYE")) continue;
            double[] tp = c.texturePx();
            int m = tp.length / 2;
            double cx = 0, cy = 0, xmin = Double.POSITIVE_INFINITY, xmax = Double.NEGATIVE_INFINITY;
            for (int k = 0; k < m; k++) {
                cx += tp[2 * k] / m;
                cy += tp[2 * k + 1] / m;
                xmin = Math.min(xmin, tp[2 * k]);
                xmax = Math.max(xmax, tp[2 * k]);
            }
            double photoLuma = meanLuma(photo, cx, cy, DISC * (xmax - xmin));
            double[] onCap = capPoint(capped, plain.vertexCount(), cx / photo.width, 1 - cy / photo.height);
            assertTrue(onCap != null, which + " " + c.name() + ": no cap shows the photo's eye centre");
            Vector3f at = camera.project(onCap[0], onCap[1], onCap[2], SIZE, SIZE, new Vector3f());
            double rxmin = Double.POSITIVE_INFINITY, rxmax = Double.NEGATIVE_INFINITY;
            Vector3f q = new Vector3f();
            for (int k = 0; k < c.points3d().length / 3; k++) {
                camera.project(c.points3d()[3 * k], c.points3d()[3 * k + 1], c.points3d()[3 * k + 2], SIZE, SIZE, q);
                rxmin = Math.min(rxmin, q.x);
                rxmax = Math.max(rxmax, q.x);
            }
            double renderLuma = meanLuma(render, at.x, at.y, DISC * (rxmax - rxmin));
            System.out.printf("iris %s %s: photo %.1f, render %.1f%n", which, c.name(), photoLuma, renderLuma);
            assertTrue(Math.abs(renderLuma - photoLuma) <= MAX_LUMA_DIFFERENCE, which + " " + c.name() + ": the rendered iris has luma "
                    + renderLuma + ", the photo's " + photoLuma);
        }
    }

    private static Project read(Path file) {
        try {
            return ProjectIO.read(file);
        } catch (IOException e) {
            throw new IllegalStateException(file + ": " + e.getMessage(), e);
        }
    }

    /** The 3D point of the caps' triangles (those with a vertex beyond the head's) whose UVs contain (u, v); null if none. */
    static double[] capPoint(Mesh m, int headVertices, double u, double v) {
        int[] t = m.triangles();
        double[] uv = m.texCoords(), p = m.positions();
        double[] best = null;
        double bestDepth = Double.NEGATIVE_INFINITY;
        for (int f = 0; f < t.length; f += 3) {
            int a = t[f], b = t[f + 1], c = t[f + 2];
            if (a < headVertices && b < headVertices && c < headVertices) continue;
            double x0 = uv[2 * a], y0 = uv[2 * a + 1], x1 = uv[2 * b], y1 = uv[2 * b + 1], x2 = uv[2 * c], y2 = uv[2 * c + 1];
            double det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
            if (Math.abs(det) < 1e-15) continue;
            double l1 = ((u - x0) * (y2 - y0) - (x2 - x0) * (v - y0)) / det, l2 = ((x1 - x0) * (v - y0) - (u - x0) * (y1 - y0)) / det;
            double l0 = 1 - l1 - l2;
            if (l0 < -1e-9 || l1 < -1e-9 || l2 < -1e-9) continue;
            double[] q = new double[3];
            for (int k = 0; k < 3; k++) q[k] = l0 * p[3 * a + k] + l1 * p[3 * b + k] + l2 * p[3 * c + k];
            // the tube and the back cap may both contain the point: the one nearest the camera (+z) shows
            if (q[2] > bestDepth) {
                bestDepth = q[2];
                best = q;
            }
        }
        return best;
    }

    static double meanLuma(InterleavedU8 img, double cx, double cy, double r) {
        double sum = 0;
        int n = 0;
        for (int y = (int) Math.floor(cy - r); y <= (int) Math.ceil(cy + r); y++) {
            for (int x = (int) Math.floor(cx - r); x <= (int) Math.ceil(cx + r); x++) {
                if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
                if ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) > r * r) continue;
                int c = Rgba.get(img, x, y);
                sum += 0.299 * ((c >> 16) & 255) + 0.587 * ((c >> 8) & 255) + 0.114 * (c & 255);
                n++;
            }
        }
        return sum / Math.max(1, n);
    }
}
