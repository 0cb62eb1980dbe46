package org.facefit.paint.job;

import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;
import java.util.List;
import org.facefit.mesh.Mesh;
import org.facefit.paint.AnalogyResult;

/**
 * A painted face and how it came about: the analogy's images A (the photo's portrait), A′ (the photo), B (the
 * face's portrait) and B′ (painted), each component's masks and analogy, and the texture baked from B′.
 *
 * @param texture    the face's texture in its mesh's UV layout, RGBA, opaque
 * @param mesh       the face with those UVs
 * @param a          portrait of the photo
 * @param aPrime     the photo, in A's frame
 * @param b          portrait of the face
 * @param bPrime     the painting in B's frame (transparent outside every component)
 * @param components per component, in painting order
 * @param bakeMillis time to bake B′ into the texture
 */
public record PaintedFace(InterleavedU8 texture, Mesh mesh, InterleavedU8 a, InterleavedU8 aPrime, InterleavedU8 b,
                          InterleavedU8 bPrime, List<Component> components, double bakeMillis) {

    /**
     * One face component's part.
     *
     * @param name       e.g. {@code left-eye} (the subject's left)
     * @param sourceMask where it lies in A and A′ (1 inside)
     * @param targetMask where it lies in B, margin included
     * @param analogy    its own analogy (B′ of this component alone, the source map)
     * @param millis     its wall-clock time
     */
    public record Component(String name, GrayU8 sourceMask, GrayU8 targetMask, AnalogyResult analogy, double millis) {
    }
}
