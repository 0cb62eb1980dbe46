package org.facefit.image.io;

import boofcv.struct.image.InterleavedU8;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Iterator;
import java.util.Locale;
import javax.imageio.IIOException;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.ImageTypeSpecifier;
import javax.imageio.event.IIOReadWarningListener;
import javax.imageio.stream.ImageInputStream;
import javax.imageio.stream.MemoryCacheImageInputStream;
import org.facefit.files.AtomicFiles;
import org.facefit.files.InputFiles;
import org.facefit.image.Rgba;

/**
 * The one adapter between image files and the core's images ({@link Rgba}: BoofCV
 * {@link InterleavedU8}, RGBA): reads PNG, JPEG, BMP (and GIF, whatever {@link ImageIO} decodes),
 * writes PNG, JPEG or BMP by the file's extension. The only core place that uses {@code javax.imageio}
 * and {@code java.awt.image}.
 *
 * <p>Reading: the header's width and height are read first ({@link ImageReader#getWidth} on the
 * stream, no pixel decoded) and checked against {@link #MAX_PIXELS} before any pixel is allocated.
 * Samples are taken as stored in the file, without colour management: grey PNGs give their stored
 * grey (ImageIO's {@code getRGB} would gamma-convert them as linear grey), 16-bit samples their high
 * byte, palettes their entries. Every failure is an {@link ImageFormatException} whose one-line message
 * names the file and the problem (not an image, too large, truncated data, a corrupt chunk as the
 * decoder reports it). A JPEG or a PNG whose data ends early is an error even when a viewer would
 * show its first rows (the rest grey): a texture half grey would be mapped onto the head without a
 * word, so the message names the damage and the file is not used.
 *
 * <p>Memory: 8-bit RGB, RGBA and grey PNGs are decoded straight into the RGBA result
 * ({@link RasterRgba#target}); other kinds into the decoder's raster (at most
 * {@link #MAX_DECODED_BYTES}) converted to RGBA row by row; {@link #readToFit} reduces while converting, so a use that needs fewer
 * pixels never holds a full-size RGBA copy. Writing hands the encoders a view on the image's own
 * bytes ({@link RasterRgba#view}, no copy) for PNG, a 3-byte copy for JPEG and BMP.
 *
 * <p>Writing goes through {@link AtomicFiles}: a reader sees the old or the complete new file. Opaque
 * images are written as RGB, translucent ones as RGBA (PNG only; JPEG and BMP drop alpha).
 *
 * <p>No own PNG codec is kept: measured against the hand-written one this adapter replaced (JDK 17,
 * 2 shared cores, 22 Dec 2026, best of 5 after warm-up) ImageIO decodes the embedded 512×512 portrait
 * in 27–32 ms (own 20–30 ms) and encodes an 800×800 render in 76–113 ms (own 135–208 ms); its files
 * are larger (300 KB against 148 KB for that render: it filters less cleverly), which no caller
 * minds. 16-bit files keep the behaviour the own codec had (high byte).
 */
public final class ImageFiles {
    /**
     * The largest image read: 2^26 pixels (8192 × 8192), 256 MiB as RGBA. With the decoder's own
     * raster (at most {@link #MAX_DECODED_BYTES}) a read stays under 1 GB whatever the file declares.
     */
    public static final long MAX_PIXELS = 1L << 26;
    /** The largest raster a decoder may allocate, from the header's size and sample depth: 512 MiB. */
    public static final long MAX_DECODED_BYTES = 1L << 29;

    private ImageFiles() {
    }

    /**
     * Reads an image file into a new RGBA image.
     *
     * @throws NoSuchFileException   the file does not exist
     * @throws ImageFormatException a one-line message naming the file and the problem
     */
    public static InterleavedU8 read(Path file) throws IOException {
        return readToFit(file, Integer.MAX_VALUE).image();
    }

    /**
     * An image as read for a use that needs at most {@code maxSide} pixels a side: the decoded image
     * reduced by the smallest power-of-two factor that fits it, by box averages, row by row while it
     * is converted (no full-size RGBA copy is made), and the file's own size (what pixel coordinates
     * on the file refer to).
     */
    public record Fitted(InterleavedU8 image, int fileWidth, int fileHeight) {
        /** Output pixels per file pixel along x (1 when not reduced). */
        public double scaleX() { return (double) image.width / fileWidth; }
        /** Output pixels per file pixel along y (1 when not reduced). */
        public double scaleY() { return (double) image.height / fileHeight; }
        /** True when the image was reduced. */
        public boolean reduced() { return image.width != fileWidth || image.height != fileHeight; }
    }

    /**
     * Reads an image file reduced to at most {@code maxSide} pixels a side (see {@link Fitted}); the
     * size limits ({@link #MAX_PIXELS}, {@link #MAX_DECODED_BYTES}) apply to the file's size.
     *
     * @throws NoSuchFileException   the file does not exist
     * @throws ImageFormatException a one-line message naming the file and the problem
     */
    public static Fitted readToFit(Path file, int maxSide) throws IOException {
        if (maxSide < 1) throw new IllegalArgumentException("maxSide must be positive, got " + maxSide);
        String name = file.toString();
        try {
            InputFiles.requireRegularFile(file);
        } catch (NoSuchFileException e) {
            throw new NoSuchFileException(name, null, "no such image file");
        } catch (InputFiles.NotRegularFileException e) {
            throw new ImageFormatException(name, -1, e.getReason());
        }
        try (ImageInputStream in = ImageIO.createImageInputStream(file.toFile())) {
            return read(in, name, maxSide);
        }
    }

    /**
     * Reads an image from {@code in} (not closed) into a new RGBA image; {@code name} stands for the
     * source in error messages.
     *
     * @throws ImageFormatException a one-line message naming the source and the problem
     */
    public static InterleavedU8 read(InputStream in, String name) throws IOException {
        try (ImageInputStream iis = new MemoryCacheImageInputStream(in)) {
            return read(iis, name, Integer.MAX_VALUE).image();
        }
    }

    private static Fitted read(ImageInputStream in, String name, int maxSide) throws IOException {
        if (in == null) throw new ImageFormatException(name, -1, "cannot open the file");
        if (PngChunks.isPng(in)) PngChunks.check(in, name);
        Iterator<ImageReader> readers = ImageIO.getImageReaders(in);
        if (!readers.hasNext()) throw new ImageFormatException(name, -1, "not an image in a known format (PNG, JPEG, BMP, GIF)");
        ImageReader reader = readers.next();
        BufferedImage img;
        RasterRgba.Target[] direct = new RasterRgba.Target[1];
        try {
            reader.setInput(in, true, true);
            img = decode(reader, name, direct);
        } finally {
            reader.dispose();
        }
        int w = img.getWidth(), h = img.getHeight();
        int factor = RasterRgba.factorToFit(w, h, maxSide);
        if (direct[0] != null && factor == 1) return new Fitted(direct[0].finish(), w, h);
        if (direct[0] != null) img = RasterRgba.view(direct[0].finish(), true);
        return new Fitted(RasterRgba.convert(img, factor), w, h);
    }

    /** Decodes image 0; {@code direct[0]} is set when the decoder wrote straight into an RGBA image. */
    private static BufferedImage decode(ImageReader reader, String name, RasterRgba.Target[] direct) throws ImageFormatException {
        String format = format(reader);
        int w, h;
        try {
            w = reader.getWidth(0);
            h = reader.getHeight(0);
        } catch (IOException | RuntimeException e) {
            throw new ImageFormatException(name, -1, "cannot read the " + format + " header (" + problem(e) + ")");
        }
        checkSize(name, format, w, h);
        long bytes = decodedBytes(reader, w, h);
        if (bytes > MAX_DECODED_BYTES) {
            throw new ImageFormatException(name, -1, "image of " + w + "x" + h + " pixels needs " + (bytes >> 20)
                    + " MiB to decode (limit " + (MAX_DECODED_BYTES >> 20) + " MiB)");
        }
        String[] truncated = new String[1];
        reader.addIIOReadWarningListener(new IIOReadWarningListener() {
            @Override
            public void warningOccurred(ImageReader source, String warning) {
                if (warning != null && warning.toLowerCase(Locale.ROOT).contains("premature end")) truncated[0] = warning;
            }
        });
        BufferedImage img;
        try {
            direct[0] = RasterRgba.target(reader, format, w, h);
            img = direct[0] != null ? reader.read(0, direct[0].param()) : reader.read(0);
        } catch (IIOException e) {
            throw new ImageFormatException(name, -1, "corrupt or truncated " + format + " data (" + problem(e) + ")");
        } catch (java.io.EOFException | IndexOutOfBoundsException e) {
            throw new ImageFormatException(name, -1, "truncated " + format + " data (the file ends before the last pixel row)");
        } catch (IOException | RuntimeException e) {
            throw new ImageFormatException(name, -1, "cannot decode the " + format + " data (" + problem(e) + ")");
        }
        if (truncated[0] != null) {
            throw new ImageFormatException(name, -1, "truncated " + format + " data (" + truncated[0] + "); a partial image is not used");
        }
        return img;
    }

    /** Refuses a header size that is empty or beyond {@link #MAX_PIXELS}. */
    static void checkSize(String name, String format, int w, int h) throws ImageFormatException {
        if (w <= 0 || h <= 0) throw new ImageFormatException(name, -1, format + " header gives an image of " + w + "x" + h + " pixels");
        if ((long) w * h > MAX_PIXELS) {
            throw new ImageFormatException(name, -1, "image of " + w + "x" + h + " pixels is too large (limit " + MAX_PIXELS + " pixels)");
        }
    }

    /**
     * The bytes the decoder's raster will take, from the header's first image type (bits of all
     * samples of a pixel); 8 bytes a pixel (16-bit RGBA, the most ImageIO allocates) when the type
     * cannot be read without decoding.
     */
    private static long decodedBytes(ImageReader reader, int w, int h) {
        int bits = 64;
        try {
            ImageTypeSpecifier t = reader.getRawImageType(0);
            if (t == null) {
                Iterator<ImageTypeSpecifier> it = reader.getImageTypes(0);
                t = it.hasNext() ? it.next() : null;
            }
            if (t != null) {
                int sum = 0;
                for (int size : t.getSampleModel().getSampleSize()) sum += size;
                bits = Math.max(sum, 8);
            }
        } catch (IOException | RuntimeException e) {
            // keep the worst case
        }
        return (long) w * h * bits / 8;
    }

    private static String format(ImageReader reader) {
        try {
            return reader.getFormatName().toUpperCase(Locale.ROOT);
        } catch (IOException e) {
            return "image";
        }
    }

    /** The innermost message of {@code e}'s causes, on one line. */
    private static String problem(Throwable e) {
        StringBuilder s = new StringBuilder();
        for (Throwable t = e; t != null; t = t.getCause()) {
            String m = t.getMessage() == null ? t.getClass().getSimpleName() : t.getMessage();
            if (s.indexOf(m) < 0) s.append(s.length() == 0 ? "" : ": ").append(m);
            if (t.getCause() == t) break;
        }
        return s.toString().replace('\n', ' ');
    }

    /**
     * Writes {@code image} atomically as PNG, JPEG ({@code .jpg}, {@code .jpeg}) or BMP by the file's
     * extension (PNG for any other).
     */
    public static void write(InterleavedU8 image, Path file) throws IOException {
        String format = formatOf(file);
        BufferedImage b = format.equals("png") ? RasterRgba.view(image, !Rgba.isOpaque(image)) : RasterRgba.opaqueCopy(image);
        AtomicFiles.write(file, out -> encode(b, format, out, file));
    }

    /** Writes {@code image} atomically as PNG (whatever the extension). */
    public static void writePng(InterleavedU8 image, Path file) throws IOException {
        BufferedImage b = RasterRgba.view(image, !Rgba.isOpaque(image));
        AtomicFiles.write(file, out -> encode(b, "png", out, file));
    }

    /** {@code image} encoded as PNG in memory (to embed it in another file, such as a binary glTF). */
    public static byte[] pngBytes(InterleavedU8 image) throws IOException {
        BufferedImage b = RasterRgba.view(image, !Rgba.isOpaque(image));
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        if (!ImageIO.write(b, "png", out)) throw new IOException("no PNG writer");
        return out.toByteArray();
    }

    private static void encode(BufferedImage b, String format, OutputStream out, Path file) throws IOException {
        if (!ImageIO.write(b, format, out)) throw new IOException(file + ": no " + format.toUpperCase(Locale.ROOT) + " writer");
    }

    private static String formatOf(Path file) {
        String n = file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (n.endsWith(".jpg") || n.endsWith(".jpeg")) return "jpeg";
        if (n.endsWith(".bmp")) return "bmp";
        return "png";
    }

    /**
     * Converts any BufferedImage to an RGBA image: component images (grey, grey + alpha, RGB, RGBA,
     * 8 or 16 bits) by their stored samples (16-bit ones by the high byte), all others (palettes,
     * packed pixels) through {@link BufferedImage#getRGB}.
     */
    public static InterleavedU8 fromBufferedImage(BufferedImage img) {
        return RasterRgba.convert(img, 1);
    }

    /** Converts to a new TYPE_INT_ARGB BufferedImage (for display in Swing), one row at a time. */
    public static BufferedImage toBufferedImage(InterleavedU8 image) {
        int w = image.width;
        BufferedImage b = new BufferedImage(w, image.height, BufferedImage.TYPE_INT_ARGB);
        int[] row = new int[w];
        byte[] d = image.data;
        for (int y = 0; y < image.height; y++) {
            for (int x = 0, k = image.getIndex(0, y); x < w; x++, k += Rgba.BANDS) {
                row[x] = (d[k + 3] & 0xFF) << 24 | (d[k] & 0xFF) << 16 | (d[k + 1] & 0xFF) << 8 | (d[k + 2] & 0xFF);
            }
            b.setRGB(0, y, w, 1, row, 0, w);
        }
        return b;
    }
}
