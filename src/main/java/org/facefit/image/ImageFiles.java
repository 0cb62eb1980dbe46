package org.facefit.image;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.facefit.imaging.ImageFormatException;
import org.facefit.imaging.Png;
import org.facefit.imaging.RgbImage;

/**
 * Reads photos of any common format (PNG, JPEG, BMP, GIF — whatever {@link ImageIO} knows) into the
 * core's {@link RgbImage}, and writes PNG. Lives outside the core because it uses {@code javax.imageio}
 * and {@code java.awt.image}; the core itself reads and writes PNG with {@link Png}.
 */
public final class ImageFiles {
    private ImageFiles() {
    }

    /**
     * Reads an image file. PNGs go through the core decoder first (exact, no colour management);
     * if that cannot handle the file (e.g. interlaced), ImageIO is tried.
     *
     * @throws ImageFormatException a one-line message naming the file and the problem
     */
    public static RgbImage read(Path file) throws IOException {
        if (!Files.isRegularFile(file)) {
            if (!Files.exists(file)) throw new NoSuchFileException(file.toString(), null, "no such image file");
            throw new ImageFormatException(file.toString(), -1, "not a regular file");
        }
        ImageFormatException pngError = null;
        if (looksLikePng(file)) {
            try {
                return Png.read(file);
            } catch (ImageFormatException e) {
                pngError = e;
            }
        }
        BufferedImage img;
        try {
            img = ImageIO.read(file.toFile());
        } catch (IOException | RuntimeException e) {
            if (pngError != null) throw pngError;
            throw new ImageFormatException(file.toString(), -1, "cannot decode image (" + e.getMessage() + ")");
        }
        if (img == null) {
            if (pngError != null) throw pngError;
            throw new ImageFormatException(file.toString(), -1, "not an image in a known format (PNG, JPEG, BMP, GIF)");
        }
        return fromBufferedImage(img);
    }

    private static boolean looksLikePng(Path file) throws IOException {
        try (InputStream in = Files.newInputStream(file)) {
            byte[] b = in.readNBytes(4);
            return b.length == 4 && (b[0] & 0xFF) == 137 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G';
        }
    }

    /** Writes {@code image} as PNG, atomically (see {@link Png#write(RgbImage, Path)}). */
    public static void writePng(RgbImage image, Path file) throws IOException {
        Png.write(image, file);
    }

    /** Converts any BufferedImage to an RgbImage (sRGB, ARGB). */
    public static RgbImage fromBufferedImage(BufferedImage img) {
        int w = img.getWidth(), h = img.getHeight();
        int[] argb = img.getRGB(0, 0, w, h, null, 0, w);
        return new RgbImage(w, h, argb);
    }

    /** Converts to a new TYPE_INT_ARGB BufferedImage (for display in Swing). */
    public static BufferedImage toBufferedImage(RgbImage image) {
        BufferedImage b = new BufferedImage(image.width(), image.height(), BufferedImage.TYPE_INT_ARGB);
        b.setRGB(0, 0, image.width(), image.height(), image.argb(), 0, image.width());
        return b;
    }
}
