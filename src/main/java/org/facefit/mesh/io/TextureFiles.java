package org.facefit.mesh.io;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Locale;
import org.facefit.image.Downsample;
import org.facefit.image.io.ImageFiles;

/**
 * Reads a project's texture: an image file (PNG, JPEG, BMP), or the base-colour texture embedded in a
 * glTF/GLB mesh file, which the application accepts as a texture source when such a mesh is opened.
 * The command line, the teaching pipeline and the application read project textures through here, so
 * a project saved by one opens in the others.
 */
public final class TextureFiles {
    private TextureFiles() {
    }

    /** The texture in {@code file}; a mesh file without an embedded texture is an error naming the file. */
    public static InterleavedU8 read(Path file) throws IOException {
        if (!isMeshFile(file)) return ImageFiles.read(file);
        MeshReadResult r = MeshIO.readWithWarnings(file);
        if (r.texture() == null) throw new IOException(file + ": has no embedded texture");
        return r.texture();
    }

    /**
     * The texture in {@code file} for a use that needs at most {@code maxSide} pixels a side, with
     * the file's own size (see {@link ImageFiles#readToFit}); an embedded texture is halved to fit.
     */
    public static ImageFiles.Fitted readToFit(Path file, int maxSide) throws IOException {
        if (!isMeshFile(file)) return ImageFiles.readToFit(file, maxSide);
        InterleavedU8 full = read(file);
        return new ImageFiles.Fitted(Downsample.toFit(full, maxSide), full.width, full.height);
    }

    /** True for the extensions {@link MeshIO} reads as meshes. */
    public static boolean isMeshFile(Path file) {
        String name = file.getFileName() == null ? "" : file.getFileName().toString();
        int dot = name.lastIndexOf('.');
        return dot >= 0 && MeshIO.EXTENSIONS.contains(name.substring(dot + 1).toLowerCase(Locale.ROOT));
    }
}
