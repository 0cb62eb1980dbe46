package org.facefit.paint;

import boofcv.struct.image.InterleavedU8;
import java.util.List;
import org.facefit.mesh.Mesh;

/**
 * The result of {@link FacePainter#paint}.
 *
 * @param texture         the painted texture, RGBA, opaque; outside the ten components the skin is filled in
 *                        smoothly from their borders
 * @param mesh            the face with the {@link PaintLayout}'s UVs, to be rendered with {@code texture}
 * @param textureMasks    the components in the texture
 * @param photo           the photo as painted from (A′): cropped round the face and scaled so that its outer-eye
 *                        distance equals the texture's
 * @param photoMasks      the components in {@code photo}
 * @param photoPortrait   A, the photo's structural portrait
 * @param texturePortrait B, the face's structural portrait in the texture layout
 * @param components      per component its analogy, in {@link FaceComponent} order
 * @param millis          wall time of the whole painting
 */
public record FacePainting(InterleavedU8 texture, Mesh mesh, ComponentMasks textureMasks, InterleavedU8 photo,
                           ComponentMasks photoMasks, InterleavedU8 photoPortrait, InterleavedU8 texturePortrait,
                           List<ComponentPainting> components, long millis) {
}
