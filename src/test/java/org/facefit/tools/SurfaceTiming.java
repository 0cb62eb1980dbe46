package org.facefit.tools;

import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.facefit.mesh.Bounds;
import org.facefit.render.Camera;
import org.facefit.render.OffscreenRenderer;
import org.facefit.render.PassTimes;
import org.facefit.render.SceneRenderer;

/**
 * Per-pass times of the editor's interactive frame, offscreen (OSMesa llvmpipe, no multisampling,
 * 700×653 like the main window's view), without a window: for A/B measurements of the renderer (not a
 * test; figures go to docs/benchmarks/render.md). Arguments: Loop levels (0 → 3,260 vertices, 2 → 51k),
 * {@code zoom} (the mouth, as {@link EditDragFrameRate}) or {@code whole}, frames (default 40),
 * {@code textured} or {@code shaded}, and {@code lod} to draw the interactive level of detail.
 * Writes the last frame to target/screenshots/surface-timing-LEVELS-VIEW.png.
 *
 * <pre>java -cp target/test-classes:target/classes:$(cat /tmp/cp.txt) org.facefit.tools.SurfaceTiming 2 zoom</pre>
 */
public final class SurfaceTiming {
    static final int WIDTH = 700, HEIGHT = 653;

    public static void main(String[] args) throws Exception {
        int levels = args.length > 0 ? Integer.parseInt(args[0]) : 2;
        boolean whole = args.length > 1 && args[1].equals("whole");
        int frames = args.length > 2 ? Integer.parseInt(args[2]) : 40;
        Mesh head = EmbeddedData.genericHead();
        if (levels > 0) head = Subdivision.loop(head, levels);
        head = withPlanarUvs(head);
        InterleavedU8 photo = ImageFiles.read(EmbeddedData.open(EmbeddedData.PHOTO_PNG), "photo");
        Camera cam = whole ? zoomedOut(head) : mouth(head);
        try (OffscreenRenderer r = new OffscreenRenderer(0)) {
            SceneRenderer s = r.scene();
            s.setMesh(head);
            s.setTexture(photo);
            s.setMode(args.length > 3 && args[3].equals("shaded") ? SceneRenderer.Mode.SHADED : SceneRenderer.Mode.TEXTURED);
            boolean lod = args.length > 4 && args[4].equals("lod");
            s.setInteractiveLod(lod);
            for (int i = 0; i < 5; i++) r.draw(cam, WIDTH, HEIGHT);
            PassTimes pt = new PassTimes();
            s.setPassTimes(pt);
            for (int i = 0; i < frames; i++) {
                pt.begin();
                r.draw(cam, WIDTH, HEIGHT);
            }
            s.setPassTimes(null);
            long t0 = System.nanoTime();
            for (int i = 0; i < frames; i++) r.draw(cam, WIDTH, HEIGHT);
            double plain = (System.nanoTime() - t0) / 1e6 / frames;
            System.out.printf("%d vertices, %d triangles (%d drawn), %s, %d×%d, no MSAA: frame %.2f ms (unprofiled); per pass: %s%n",
                    head.vertexCount(), head.triangleCount(), s.drawnTriangles(), whole ? "whole head" : "zoomed on the mouth", WIDTH, HEIGHT, plain, pt.snapshot());
            Path dir = Path.of("target", "screenshots");
            Files.createDirectories(dir);
            ImageFiles.writePng(r.render(cam, WIDTH, HEIGHT), dir.resolve("surface-timing-" + levels + "-" + (whole ? "whole" : "zoom") + (lod ? "-lod" : "") + ".png"));
        }
    }

    /** UVs from the front (x, y) over the bounding box: the textured path as in the editor, without a mapping session. */
    static Mesh withPlanarUvs(Mesh m) {
        Bounds b = Bounds.of(m);
        double[] p = m.positions();
        double[] uv = new double[2 * m.vertexCount()];
        for (int v = 0; v < m.vertexCount(); v++) {
            uv[2 * v] = (p[3 * v] - b.minX()) / (b.maxX() - b.minX());
            uv[2 * v + 1] = (p[3 * v + 1] - b.minY()) / (b.maxY() - b.minY());
        }
        return Mesh.builder(p.clone(), m.triangles().clone()).texCoords(uv, m.triangles().clone()).build();
    }

    /** Front view fitted to the head, as the window after fit(). */
    static Camera zoomedOut(Mesh m) {
        return new Camera().preset(Camera.Preset.FRONT).fit(Bounds.of(m)).zoom(0.8);
    }

    /** Looking at the lower front of the face from the distance the drag tool uses (12 × a mouth half-width of ≈0.25). */
    static Camera mouth(Mesh m) {
        Bounds b = Bounds.of(m);
        double cx = (b.minX() + b.maxX()) / 2, y = b.minY() + 0.30 * (b.maxY() - b.minY());
        return new Camera().preset(Camera.Preset.FRONT).target(cx, y, b.maxZ() - 0.1 * (b.maxZ() - b.minZ())).distance(3.0);
    }
}
