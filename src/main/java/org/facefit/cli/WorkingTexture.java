package org.facefit.cli;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.TexturePoint;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.io.TextureFiles;
import org.facefit.project.Project;

/**
 * A project's texture at the resolution a command works at: a photo larger than {@code maxSide} a
 * side is read reduced by a power of two (box averages while decoding, {@link ImageFiles#readToFit})
 * and the project's texture points are scaled with it ({@code x' = x·w'/W}, {@code y' = y·h'/H}), so
 * every texture coordinate {@code u = x/W, v = 1 − y/H} is the same on the reduced photo. Memory and
 * time then follow the working size, not the file's: an 8192² photo is mapped at 2048².
 */
record WorkingTexture(InterleavedU8 image, int fileWidth, int fileHeight) {
    /** True when the photo was reduced (and the project's texture points scaled). */
    boolean reduced() {
        return image.width != fileWidth || image.height != fileHeight;
    }

    /** The project's texture within {@code maxSide} a side, its texture points scaled to it. */
    static WorkingTexture load(Project p, int maxSide) throws CliException {
        if (p.textureSource().equals(Project.EMBEDDED_PORTRAIT)) {
            InterleavedU8 img = ProjectSources.loadTexture(p);
            return new WorkingTexture(img, img.width, img.height);
        }
        ImageFiles.Fitted f;
        try {
            f = TextureFiles.readToFit(p.resolve(p.textureSource()), maxSide);
        } catch (IOException e) {
            throw new CliException(RenderCommand.describe(e), 2);
        }
        scalePoints(p, f.image(), f.fileWidth(), f.fileHeight());
        return new WorkingTexture(f.image(), f.fileWidth(), f.fileHeight());
    }

    /** A photo decoded already reduced ({@code f}); the project's texture points, in the file's pixels, scaled to it. */
    static WorkingTexture of(Project p, ImageFiles.Fitted f) {
        scalePoints(p, f.image(), f.fileWidth(), f.fileHeight());
        return new WorkingTexture(f.image(), f.fileWidth(), f.fileHeight());
    }

    private static void scalePoints(Project p, InterleavedU8 img, int fileWidth, int fileHeight) {
        if (img.width == fileWidth && img.height == fileHeight) return;
        double sx = (double) img.width / fileWidth, sy = (double) img.height / fileHeight;
        for (Correspondence c : p.correspondences().all()) {
            TexturePoint t = c.texture();
            p.correspondences().moveTexturePoint(c.id(), new TexturePoint(t.x() * sx, t.y() * sy));
        }
    }
}
