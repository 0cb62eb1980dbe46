package org.facefit.teach.paint;

import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.facefit.image.Draw;
import org.facefit.image.PixelFont;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.paint.job.PaintedFace;

/**
 * The pictures of the painting stages ({@link PaintStage}), display-free: two panels side by side, each
 * {@value #PANEL} px square, a title strip above. A per-component stage shows the whole image with everything outside
 * the component dimmed and the region's border marked, and beside it the region enlarged.
 */
public final class PaintStagePictures {
    /** Side of one panel, pixels. */
    public static final int PANEL = 480;
    /** Height of the title strip. */
    public static final int STRIP = 28;
    private static final int BORDER = 0xFFD21F;

    private PaintStagePictures() {
    }

    /** How many pictures a painting of {@code components} components has: five per component and the texture. */
    public static int count(int components) {
        return (PaintStage.values().length - 1) * components + 1;
    }

    /** The picture of {@code stage} for component {@code k} (ignored by {@link PaintStage#TEXTURE}). */
    public static InterleavedU8 render(PaintedFace p, PaintStage stage, int k) {
        InterleavedU8 left, right;
        String title;
        if (stage == PaintStage.TEXTURE) {
            left = p.bPrime();
            right = p.texture();
            title = stage.number() + ". " + stage.label() + "  (LEFT: B PRIME BLENDED, RIGHT: THE TEXTURE)";
        } else {
            PaintedFace.Component c = p.components().get(k);
            boolean source = stage == PaintStage.A || stage == PaintStage.A_PRIME;
            GrayU8 mask = source ? c.sourceMask() : c.targetMask();
            InterleavedU8 img = switch (stage) {
                case A -> p.a();
                case A_PRIME -> p.aPrime();
                case B -> p.b();
                case SEARCH -> sourceMap(c, p.aPrime().width);
                default -> c.analogy().image();
            };
            if (stage == PaintStage.SEARCH) {
                left = img;
                right = outlined(dimmed(positionColours(c.sourceMask()), c.sourceMask()), c.sourceMask());
                title = stage.number() + ". " + stage.label() + " - " + c.name() + "  (LEFT: SOURCE MAP, RIGHT: A PRIME)";
            } else {
                left = outlined(dimmed(img, mask), mask);
                right = crop(img, mask);
                title = stage.number() + ". " + stage.label() + " - " + c.name();
            }
        }
        InterleavedU8 sheet = Rgba.create(2 * PANEL, PANEL + STRIP);
        Draw.fillRect(sheet, 0, 0, 2 * PANEL, STRIP, 0xF2F2F2);
        PixelFont.draw(sheet, 8, (STRIP - 2 * PixelFont.HEIGHT) / 2, title, 2, 0x1A1A1A);
        Draw.paste(sheet, scaled(left, PANEL), 0, STRIP);
        Draw.paste(sheet, scaled(right, PANEL), PANEL, STRIP);
        return sheet;
    }

    /** Every picture into {@code dir} as {@link PaintStage#fileStem}.png; returns the files in stage order. */
    public static List<Path> exportAll(PaintedFace p, Path dir) throws IOException {
        Files.createDirectories(dir);
        List<Path> out = new ArrayList<>();
        for (PaintStage s : PaintStage.values()) {
            int n = s.perComponent() ? p.components().size() : 1;
            for (int k = 0; k < n; k++) {
                Path f = dir.resolve(s.fileStem(s.perComponent() ? p.components().get(k).name() : "") + ".png");
                ImageFiles.writePng(render(p, s, k), f);
                out.add(f);
            }
        }
        return out;
    }

    /**
     * The source map as false colour: each synthesised pixel coloured by the position (x, y) of the A′ pixel it copies
     * within the bounding box of the component's source region (red = x, green = y, blue = 255 − their mean), so the
     * whole colour range spans the region; black where nothing was synthesised. {@code aw}: A′'s width.
     */
    static InterleavedU8 sourceMap(PaintedFace.Component c, int aw) {
        InterleavedU8 img = c.analogy().image();
        InterleavedU8 out = Rgba.create(img.width, img.height);
        int[] box = box(c.sourceMask());
        int[] src = c.analogy().source();
        for (int i = 0; i < src.length; i++) {
            int rgb = src[i] < 0 ? 0 : positionColour(src[i] % aw, src[i] / aw, box);
            put(out, i % img.width, i / img.width, rgb);
        }
        return out;
    }

    /** Every pixel of the mask's image in the colour of its position ({@link #sourceMap}'s key). */
    static InterleavedU8 positionColours(GrayU8 mask) {
        int[] box = box(mask);
        InterleavedU8 out = Rgba.create(mask.width, mask.height);
        for (int y = 0; y < mask.height; y++) for (int x = 0; x < mask.width; x++) put(out, x, y, positionColour(x, y, box));
        return out;
    }

    /** x0, y0, x1, y1 of the mask's pixels (the whole image when empty). */
    static int[] box(GrayU8 mask) {
        int x0 = mask.width, y0 = mask.height, x1 = -1, y1 = -1;
        for (int y = 0; y < mask.height; y++) {
            for (int x = 0; x < mask.width; x++) {
                if (mask.get(x, y) == 0) continue;
                x0 = Math.min(x0, x);
                y0 = Math.min(y0, y);
                x1 = Math.max(x1, x);
                y1 = Math.max(y1, y);
            }
        }
        return x1 < 0 ? new int[] {0, 0, mask.width - 1, mask.height - 1} : new int[] {x0, y0, x1, y1};
    }

    static int positionColour(int x, int y, int[] box) {
        int r = channel(x, box[0], box[2]), g = channel(y, box[1], box[3]), b = 255 - (r + g) / 2;
        return (r << 16) | (g << 8) | b;
    }

    private static int channel(int v, int lo, int hi) {
        return Math.max(0, Math.min(255, 255 * (v - lo) / Math.max(1, hi - lo)));
    }

    /** Outside the mask at a third of its brightness. */
    static InterleavedU8 dimmed(InterleavedU8 img, GrayU8 mask) {
        InterleavedU8 out = Rgba.create(img.width, img.height);
        for (int y = 0; y < img.height; y++) {
            for (int x = 0; x < img.width; x++) {
                int v = Rgba.get(img, x, y);
                if (mask.get(x, y) == 0) v = ((v >> 16 & 0xFF) / 3) << 16 | ((v >> 8 & 0xFF) / 3) << 8 | (v & 0xFF) / 3;
                put(out, x, y, v & 0xFFFFFF);
            }
        }
        return out;
    }

    /** The mask's border pixels drawn in yellow. */
    static InterleavedU8 outlined(InterleavedU8 img, GrayU8 mask) {
        for (int y = 0; y < mask.height; y++) {
            for (int x = 0; x < mask.width; x++) {
                if (mask.get(x, y) == 0) continue;
                boolean edge = x == 0 || y == 0 || x == mask.width - 1 || y == mask.height - 1 || mask.get(x - 1, y) == 0
                        || mask.get(x + 1, y) == 0 || mask.get(x, y - 1) == 0 || mask.get(x, y + 1) == 0;
                if (edge) put(img, x, y, BORDER);
            }
        }
        return img;
    }

    /** The mask's bounding square (a little wider), or the whole image when the mask is empty. */
    static InterleavedU8 crop(InterleavedU8 img, GrayU8 mask) {
        int[] b = box(mask);
        int x0 = b[0], y0 = b[1], x1 = b[2], y1 = b[3];
        int side = Math.max(x1 - x0, y1 - y0) + 9, cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
        InterleavedU8 out = Rgba.create(side, side);
        for (int y = 0; y < side; y++) {
            for (int x = 0; x < side; x++) {
                int sx = cx - side / 2 + x, sy = cy - side / 2 + y;
                if (sx >= 0 && sy >= 0 && sx < img.width && sy < img.height) put(out, x, y, Rgba.get(img, sx, sy) & 0xFFFFFF);
            }
        }
        return out;
    }

    /** Nearest-neighbour scaling to a {@code side} square (letterboxed in black). */
    static InterleavedU8 scaled(InterleavedU8 img, int side) {
        InterleavedU8 out = Rgba.create(side, side);
        double f = (double) side / Math.max(img.width, img.height);
        int w = (int) Math.round(img.width * f), h = (int) Math.round(img.height * f), ox = (side - w) / 2, oy = (side - h) / 2;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int sx = Math.min(img.width - 1, (int) (x / f)), sy = Math.min(img.height - 1, (int) (y / f));
                put(out, ox + x, oy + y, Rgba.get(img, sx, sy) & 0xFFFFFF);
            }
        }
        return out;
    }

    private static void put(InterleavedU8 img, int x, int y, int rgb) {
        Rgba.set(img, x, y, 0xFF000000 | rgb);
    }

}
