package org.facefit.facespace;

/**
 * The face regions of the paper's two-level hierarchy (Fig. 2): each has its own PCA space under
 * the global one. Both eyes form one region, as do both eyebrows and both cheeks.
 */
public enum FaceRegion {
    EYES, EYEBROWS, NOSE, MOUTH, CHEEKS, FOREHEAD, CHIN, FACE_BORDER
}
