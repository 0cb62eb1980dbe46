package org.facefit.ui;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Optional;
import org.facefit.files.InputFiles;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Material;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshFormatException;
import org.facefit.mesh.io.MeshIO;
import org.facefit.mesh.io.MeshReadResult;
import org.facefit.mesh.io.TextureFiles;

/**
 * Reads the files the window opens. Every failure is an {@link IOException} whose message names the
 * file and the problem, ready for a dialog.
 */
final class FileReaders {
    private FileReaders() {
    }

    /**
     * A mesh to make the project's: one without triangles (a point cloud, a file of only comments)
     * cannot be mapped or shown and is refused here, before any offer to re-attach points onto it.
     */
    static MeshReadResult mesh(Path file) throws IOException {
        checkReadable(file);
        MeshReadResult r = MeshIO.readWithWarnings(file);
        if (r.mesh().triangleCount() == 0) {
            throw MeshFormatException.inFile(file.toString(), "has no triangles (" + r.mesh().vertexCount() + " vertices): not a surface to map");
        }
        return r;
    }

    /**
     * An image file, or the texture embedded in a mesh file (a {@code .glb}, or a {@code .gltf} with a
     * data URI): a project whose texture is the one its mesh carries names the mesh file.
     */
    static BufferedImage image(Path file) throws IOException {
        checkReadable(file);
        return ImageFiles.toBufferedImage(TextureFiles.read(file));
    }

    /** The first material texture of a mesh read from {@code objFile} that exists on disk. */
    static Optional<Path> materialTexture(Mesh mesh, Path objFile) {
        Path dir = objFile.toAbsolutePath().getParent();
        for (Material m : mesh.materials()) {
            if (m.diffuseTexture() == null || dir == null) continue;
            Path t = dir.resolve(m.diffuseTexture().replace('\\', '/'));
            if (Files.isRegularFile(t)) return Optional.of(t);
        }
        return Optional.empty();
    }

    private static void checkReadable(Path file) throws IOException {
        if (!Files.exists(file)) throw new NoSuchFileException(file.toString(), null, "no such file");
        if (Files.isDirectory(file)) throw new IOException(file + ": is a folder, not a file");
        InputFiles.requireRegularFile(file);
        if (!Files.isReadable(file)) throw new IOException(file + ": cannot be read (permission denied)");
    }

    /** One line for the user: names the file and the problem, never a stack trace. */
    static String describe(Path file, Throwable e) {
        if (e instanceof NoSuchFileException) return file + ": no such file";
        if (e instanceof MeshFormatException || e instanceof IOException) {
            String m = e.getMessage();
            return m != null && m.contains(file.toString()) ? m : file + ": " + m;
        }
        if (e instanceof OutOfMemoryError) return file + ": too large to open with the memory available";
        return file + ": could not be opened (" + e + ")";
    }
}
