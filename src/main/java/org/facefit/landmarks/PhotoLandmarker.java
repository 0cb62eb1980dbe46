package org.facefit.landmarks;

import boofcv.struct.image.InterleavedU8;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Optional;

/**
 * Face landmarks on a photo: detection on the whole frame, a second, closer detection pass when the
 * face is small in the frame or none was found (a window {@link #CLOSER_WINDOW} times each face's
 * box, and the frame in 3 × 3 overlapping half-size windows, for faces too small at 128²), the
 * largest face's 468 landmarks and irises ({@link MeshLandmarker}), run once in the detection's crop
 * and once more in the crop those landmarks give (MediaPipe's tracking crop: the result depends
 * less on the detector's box), the other faces listed.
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

    /** Every face the detector finds (both passes), largest first. */
    public List<Detection> detect(InterleavedU8 photo) {
        double side = Math.max(photo.width, photo.height);
        List<Detection> faces = new ArrayList<>(detector.detect(photo));
        if (faces.stream().allMatch(d -> Math.max(d.width(), d.height()) < SMALL_FACE * side)) {
            List<Detection> found = new ArrayList<>();
            double half = side / 2;
            for (int j = 0; j < 3; j++) {
                for (int i = 0; i < 3; i++) {
                    double cx = half / 2 + i * (photo.width - half) / 2, cy = half / 2 + j * (photo.height - half) / 2;
                    found.addAll(detector.detect(photo, new CropWindow(cx, cy, half, 0)));
                }
            }
            for (Detection d : FaceDetector.weightedNms(found)) {
                if (faces.stream().noneMatch(f -> f.iou(d) > FaceDetector.NMS_IOU)) faces.add(d);
            }
            faces.replaceAll(d -> closer(photo, d));
        }
        faces.sort(Comparator.comparingDouble(Detection::area).reversed());
        return faces;
    }

    /** The detection again in a window {@link #CLOSER_WINDOW} times its box, or itself when that finds nothing there. */
    private Detection closer(InterleavedU8 photo, Detection d) {
        double s = Math.max(d.width(), d.height()) * CLOSER_WINDOW;
        Detection best = d;
        double bestIou = FaceDetector.NMS_IOU;
        for (Detection c : detector.detect(photo, new CropWindow(d.centreX(), d.centreY(), s, 0))) {
            double iou = c.iou(d);
            if (iou > bestIou) {
                bestIou = iou;
                best = c;
            }
        }
        return best;
    }

    /** Landmarks of the largest face that the landmark model accepts; the other detections listed. */
    public LandmarkResult landmarks(InterleavedU8 photo) {
        List<Detection> faces = detect(photo);
        for (int i = 0; i < faces.size(); i++) {
            FaceLandmarks lm = mesh.landmarks(photo, faces.get(i), false);
            if (lm.presence() >= MIN_PRESENCE) {
                lm = mesh.refine(photo, lm);
                List<Detection> others = new ArrayList<>(faces);
                others.remove(i);
                return new LandmarkResult(photo.width, photo.height, Optional.of(lm), others);
            }
        }
        return new LandmarkResult(photo.width, photo.height, Optional.empty(), faces);
    }
}
