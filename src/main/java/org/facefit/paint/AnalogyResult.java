package org.facefit.paint;

import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;

/**
 * The synthesised B′ and where each of its pixels came from.
 *
 * @param image   B′ as RGBA, the size of B; pixels outside the target mask are transparent black
 * @param source  per B′ pixel (row-major) the index y·width(A) + x of the A′ pixel it copies, or −1 outside the
 *                target mask
 * @param target  the target mask at the finest level (1 where B′ was synthesised)
 * @param coherentFraction share of finest-level pixels taken by the coherence search rather than the
 *                approximate nearest neighbour
 */
public record AnalogyResult(InterleavedU8 image, int[] source, GrayU8 target, double coherentFraction) {
}
