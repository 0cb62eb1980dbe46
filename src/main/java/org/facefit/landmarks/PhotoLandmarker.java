package org.facefit.landmarks;

import boofcv.struct.image.InterleavedU8;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Optional;

/**
 * Face landmarks on a photo: detection on the whole frame, a second, closer detection pass when the
 * face is small in the frame (or none was found: the frame in overlapping half-size windows), the
 * largest face's 468 landmarks and irises ({@link MeshLandmarker}), the other faces listed.
 * Holds no state but the shared {@link FaceModels}.
 */
public final class PhotoLandmarker {
    /** A face whose box is narrower than this fraction of the frame's longer side gets a closer pass. */
    public static final double SMALL_FACE = 0.2;
    /** The closer pass looks at a window this many times the first box's longer side. */
    static final double CLOSER_WINDOW = 3.0;
    /** Below this face-presence probability the landmark model rejects the face. */
    public static final double MIN_PRESENCE = 0.5;

    private final FaceDetector detector;
    private final MeshLandmarker mesh;

    public PhotoLandmarker(FaceModels models) {
        this.detector = new FaceDetector(models);
        this.mesh = new MeshLandmarker(models);
    }

    /** Every face the detector finds (both passes merged), largest first. */
    public List<Detection> detect(InterleavedU8 photo) {
        double side = Math.max(photo.width, photo.height);
        List<Detection> all = new ArrayList<>(detector.detect(photo));
        Optional<Detection> largest = all.stream().max(Comparator.comparingDouble(Detection::area));
        if (largest.isEmpty()) {
            double half = side / 2;
            for (int j = 0; j < 3; j++) {
                for (int i = 0; i < 3; i++) {
                    double cx = half / 2 + i * (photo.width - half) / 2, cy = half / 2 + j * (photo.height - half) / 2;
                    all.addAll(detector.detect(photo, new CropWindow(cx, cy, half, 0)));
                }
            }
        } else if (Math.max(largest.get().width(), largest.get().height()) < SMALL_FACE * side) {
            for (Detection d : List.copyOf(all)) {
                double s = Math.max(d.width(), d.height()) * CLOSER_WINDOW;
                all.addAll(detector.detect(photo, new CropWindow(d.centreX(), d.centreY(), s, 0)));
            }
        }
        List<Detection> merged = new ArrayList<>(FaceDetector.weightedNms(all));
        merged.sort(Comparator.comparingDouble(Detection::area).reversed());
        return merged;
    }

    /** Landmarks of the largest face that the landmark model accepts; the other detections listed. */
    public LandmarkResult landmarks(InterleavedU8 photo) {
        List<Detection> faces = detect(photo);
        for (int i = 0; i < faces.size(); i++) {
            FaceLandmarks lm = mesh.landmarks(photo, faces.get(i));
            if (lm.presence() >= MIN_PRESENCE) {
                List<Detection> others = new ArrayList<>(faces);
                others.remove(i);
                return new LandmarkResult(photo.width, photo.height, Optional.of(lm), others);
            }
        }
        return new LandmarkResult(photo.width, photo.height, Optional.empty(), faces);
    }
}
