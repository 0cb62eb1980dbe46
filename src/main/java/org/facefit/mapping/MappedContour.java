package org.facefit.mapping;

import org.facefit.correspond.ContourPath;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.TextureContour;

/**
 * One feature contour as the mapping uses it (FaceFit paper §4.3): the project's contour, its path
 * of mesh vertices (shortest edge paths between consecutive feature points) and its texture
 * contour (the arc-length weights of each path vertex between two feature points).
 */
record MappedContour(FeatureContour contour, ContourPath path, TextureContour texture) {}
