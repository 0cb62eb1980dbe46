package org.facefit.paint;

import java.util.Arrays;
import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.ReferenceModel;
import org.facefit.mesh.MeshTopology;

/**
 * The ten face components on the texture layout, from the reference face's regions ({@link ReferenceModel#region}):
 * eyes, eyebrows and cheeks split into left and right by the sign of x on the reference face (+x = the
 * character's left); nose, mouth, forehead and chin as they are; the face border's vertices join the component of
 * the nearest labelled vertex along mesh edges. Scalp, ears and neck belong to no component.
 */
public final class TextureComponents {
    private TextureComponents() {
    }

    /** One {@link FaceComponent#ordinal()} per reference vertex, −1 for none. */
    public static int[] vertexLabels(ReferenceModel ref) {
        int n = ref.mesh().vertexCount();
        int[] label = new int[n];
        Arrays.fill(label, -1);
        double[] p = ref.mesh().positions();
        for (FaceRegion r : FaceRegion.values()) {
            if (r == FaceRegion.FACE_BORDER) continue;
            for (int v : ref.region(r)) {
                boolean left = p[3 * v] > 0;
                FaceComponent c = switch (r) {
                    case EYES -> left ? FaceComponent.LEFT_EYE : FaceComponent.RIGHT_EYE;
                    case EYEBROWS -> left ? FaceComponent.LEFT_EYEBROW : FaceComponent.RIGHT_EYEBROW;
                    case CHEEKS -> left ? FaceComponent.LEFT_CHEEK : FaceComponent.RIGHT_CHEEK;
                    case NOSE -> FaceComponent.NOSE;
                    case MOUTH -> FaceComponent.MOUTH;
                    case FOREHEAD -> FaceComponent.FOREHEAD;
                    case CHIN -> FaceComponent.CHIN;
                    case FACE_BORDER -> throw new IllegalStateException();
                };
                label[v] = c.ordinal();
            }
        }
        int[] border = ref.region(FaceRegion.FACE_BORDER);
        boolean[] open = new boolean[n];
        for (int v : border) if (label[v] < 0) open[v] = true;
        MeshTopology topo = MeshTopology.of(ref.mesh());
        int[] queue = new int[n];
        int head = 0, tail = 0;
        for (int v = 0; v < n; v++) if (label[v] >= 0) queue[tail++] = v;
        while (head < tail) {
            int v = queue[head++];
            for (int k = 0; k < topo.degree(v); k++) {
                int u = topo.neighbor(v, k);
                if (open[u]) {
                    open[u] = false;
                    label[u] = label[v];
                    queue[tail++] = u;
                }
            }
        }
        return label;
    }

    /**
     * The component masks of a texture layout of the reference topology.
     *
     * @param margin overlap margin in texels, kept on the mesh's texels
     */
    public static ComponentMasks of(TextureLayout layout, int[] vertexLabels, int margin) {
        int[] labels = layout.labels(vertexLabels);
        return new ComponentMasks(layout.width(), layout.height(), labels, margin, layout.covered());
    }

    /**
     * The masks with the texels of the eyes, brows, nose and mouth that the {@link FaceWarp} puts on a skin component
     * of the photo (forehead, cheeks, chin) given to that component: the reference regions of the features are
     * generous (a brow's reaches over the temple), and a texel is painted from the part of the photo it is
     * analogous to.
     *
     * @param warp  per texel its photo position (x, y interleaved)
     * @param photo the photo's components
     */
    public static ComponentMasks refined(ComponentMasks masks, TextureLayout layout, float[] warp, ComponentMasks photo) {
        int[] labels = masks.labels();
        int w = photo.width(), h = photo.height();
        for (int i = 0; i < labels.length; i++) {
            if (labels[i] == ComponentMasks.NONE || SKIN.contains(FaceComponent.values()[labels[i]])) continue;
            int x = (int) Math.floor(warp[2 * i]), y = (int) Math.floor(warp[2 * i + 1]);
            if (x < 0 || y < 0 || x >= w || y >= h) continue;
            int p = photo.label(x, y);
            if (p != ComponentMasks.NONE && SKIN.contains(FaceComponent.values()[p])) labels[i] = p;
        }
        return new ComponentMasks(layout.width(), layout.height(), labels, masks.margin(), layout.covered());
    }

    private static final java.util.Set<FaceComponent> SKIN = java.util.EnumSet.of(FaceComponent.FOREHEAD,
            FaceComponent.LEFT_CHEEK, FaceComponent.RIGHT_CHEEK, FaceComponent.CHIN);
}
