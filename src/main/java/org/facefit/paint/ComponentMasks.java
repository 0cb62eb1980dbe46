package org.facefit.paint;

import boofcv.struct.image.GrayU8;
import java.util.EnumMap;
import java.util.Map;

/**
 * The ten components of a face as masks in one image (a photo or a texture layout): a label image (each pixel in at
 * most one component, {@link #NONE} outside the face) and, per component, its mask widened by an overlap margin
 * (1 inside), so that neighbouring components overlap where they are blended.
 */
public final class ComponentMasks {
    /** Label of a pixel in no component. */
    public static final int NONE = -1;

    private final int width;
    private final int height;
    private final int[] labels;
    private final int margin;
    private final EnumMap<FaceComponent, GrayU8> widened = new EnumMap<>(FaceComponent.class);

    /**
     * @param labels per pixel (row-major) a {@link FaceComponent#ordinal()} or {@link #NONE}
     * @param margin overlap margin in pixels (chessboard distance), restricted to {@code allowed}
     * @param allowed pixels a widened mask may reach (row-major), null for all
     */
    public ComponentMasks(int width, int height, int[] labels, int margin, boolean[] allowed) {
        if (labels.length != width * height) throw new IllegalArgumentException("labels do not match the size");
        this.width = width;
        this.height = height;
        this.labels = labels.clone();
        this.margin = margin;
        for (FaceComponent c : FaceComponent.values()) {
            GrayU8 m = own(c);
            widened.put(c, MaskOps.dilate(m, margin, allowed));
        }
    }

    public int width() { return width; }

    public int height() { return height; }

    public int margin() { return margin; }

    /** The component's label at a pixel, {@link #NONE} outside every component. */
    public int label(int x, int y) { return labels[y * width + x]; }

    /** The label image (a copy). */
    public int[] labels() { return labels.clone(); }

    /** The component's own pixels (disjoint from the other components'). */
    public GrayU8 own(FaceComponent c) {
        GrayU8 m = new GrayU8(width, height);
        for (int i = 0; i < labels.length; i++) if (labels[i] == c.ordinal()) m.data[i] = 1;
        return m;
    }

    /** The component's pixels widened by the overlap margin (a copy). */
    public GrayU8 widened(FaceComponent c) { return widened.get(c).clone(); }

    /** Number of the component's own pixels. */
    public int count(FaceComponent c) {
        int n = 0;
        for (int l : labels) if (l == c.ordinal()) n++;
        return n;
    }

    /** The components with at least one pixel, and their own pixel counts. */
    public Map<FaceComponent, Integer> counts() {
        EnumMap<FaceComponent, Integer> m = new EnumMap<>(FaceComponent.class);
        for (FaceComponent c : FaceComponent.values()) m.put(c, count(c));
        return m;
    }
}
