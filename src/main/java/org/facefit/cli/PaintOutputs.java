package org.facefit.cli;

import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import org.facefit.paint.job.PaintedFace;
import org.facefit.render.Camera;
import org.facefit.render.GlUnavailableException;
import org.facefit.render.OffscreenRenderer;
import org.facefit.render.SceneRenderer;

/** The files of {@code paint}: texture, textured face, portraits, masks, renders. */
final class PaintOutputs {
    /** Side of the renders, pixels. */
    static final int RENDER = 800;

    private PaintOutputs() {
    }

    static void write(PaintedFace p, Path dir) throws IOException {
        ImageFiles.writePng(p.texture(), dir.resolve("texture.png"));
        MeshIO.writeObj(p.mesh(), dir.resolve("face.obj"), "texture.png");
        MeshIO.writeGlb(p.mesh(), p.texture(), dir.resolve("face.glb"));
        ImageFiles.writePng(p.a(), dir.resolve("a.png"));
        ImageFiles.writePng(p.aPrime(), dir.resolve("a-prime.png"));
        ImageFiles.writePng(p.b(), dir.resolve("b.png"));
        ImageFiles.writePng(p.bPrime(), dir.resolve("b-prime.png"));
        for (PaintedFace.Component c : p.components()) {
            ImageFiles.writePng(mask(c.sourceMask()), dir.resolve("mask-photo-" + c.name() + ".png"));
            ImageFiles.writePng(mask(c.targetMask()), dir.resolve("mask-face-" + c.name() + ".png"));
        }
    }

    /** front.png and three-quarter.png; false (and one line on {@code err}) without OpenGL. */
    static boolean renders(PaintedFace p, Path dir, PrintStream err) throws IOException {
        Mesh m = p.mesh();
        try {
            for (Camera.Preset v : new Camera.Preset[] {Camera.Preset.FRONT, Camera.Preset.THREE_QUARTER}) {
                InterleavedU8 img = OffscreenRenderer.render(m, p.texture(), Camera.of(v, Bounds.of(m)), SceneRenderer.Mode.TEXTURED, false,
                        RENDER, RENDER);
                ImageFiles.writePng(img, dir.resolve(v == Camera.Preset.FRONT ? "front.png" : "three-quarter.png"));
            }
            return true;
        } catch (GlUnavailableException e) {
            err.println("facefit paint: no OpenGL (" + e.getMessage() + "); renders skipped, the other files written");
            return false;
        }
    }

    /** A mask as black and white. */
    static InterleavedU8 mask(GrayU8 m) {
        InterleavedU8 out = Rgba.create(m.width, m.height);
        for (int y = 0; y < m.height; y++) {
            for (int x = 0; x < m.width; x++) Rgba.set(out, x, y, m.get(x, y) != 0 ? 0xFFFFFFFF : 0xFF000000);
        }
        return out;
    }
}
