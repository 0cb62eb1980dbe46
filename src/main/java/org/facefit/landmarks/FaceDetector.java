package org.facefit.landmarks;

import boofcv.struct.image.InterleavedU8;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/**
 * MediaPipe's short-range face detector around {@link FaceModels#runDetector}: the window is
 * letterboxed into the 128 × 128 input (black border, RGB in [−1, 1]), every anchor's regressors are
 * decoded relative to its centre (scale 128), logits pass a sigmoid (clipped at ±100), detections
 * below {@link #MIN_SCORE} are dropped and the rest merged by weighted non-maximum suppression
 * (IoU ≥ {@link #NMS_IOU}: boxes and keypoints averaged with score weights).
 */
final class FaceDetector {
    static final double MIN_SCORE = 0.5;
    static final double NMS_IOU = 0.3;
    private static final int COORDS = 16;
    private static final double SCALE = FaceModels.DETECTOR_SIZE;
    private static final double[] ANCHORS = SsdAnchors.centres(FaceModels.DETECTOR_SIZE);

    private final FaceModels models;

    FaceDetector(FaceModels models) {
        this.models = models;
    }

    /** Faces in the whole photo, best first. */
    List<Detection> detect(InterleavedU8 photo) {
        double side = Math.max(photo.width, photo.height);
        return detect(photo, new CropWindow(photo.width / 2.0, photo.height / 2.0, side, 0));
    }

    /** Faces in an axis-aligned square window of the photo (it may reach past the photo's edges), best first. */
    List<Detection> detect(InterleavedU8 photo, CropWindow window) {
        int n = FaceModels.DETECTOR_SIZE;
        float[][] out = models.runDetector(window.tensor(photo, n, -1f, 1f, true, false));
        float[] reg = out[0], logits = out[1];
        List<Detection> raw = new ArrayList<>();
        double x0w = window.cx() - window.size() / 2, y0w = window.cy() - window.size() / 2, s = window.size();
        for (int a = 0; a < SsdAnchors.COUNT; a++) {
            double logit = Math.max(-100, Math.min(100, logits[a]));
            double score = 1 / (1 + Math.exp(-logit));
            if (score < MIN_SCORE) continue;
            int o = a * COORDS;
            double ax = ANCHORS[2 * a], ay = ANCHORS[2 * a + 1];
            double xc = reg[o] / SCALE + ax, yc = reg[o + 1] / SCALE + ay;
            double w = reg[o + 2] / SCALE, h = reg[o + 3] / SCALE;
            double[] kp = new double[12];
            for (int k = 0; k < 6; k++) {
                kp[2 * k] = x0w + s * (reg[o + 4 + 2 * k] / SCALE + ax);
                kp[2 * k + 1] = y0w + s * (reg[o + 5 + 2 * k] / SCALE + ay);
            }
            raw.add(new Detection(x0w + s * (xc - w / 2), y0w + s * (yc - h / 2), s * w, s * h, kp, score));
        }
        return weightedNms(raw);
    }

    /** MediaPipe's weighted non-maximum suppression; the merged detection keeps the best score. */
    static List<Detection> weightedNms(List<Detection> in) {
        List<Detection> rest = new ArrayList<>(in);
        rest.sort(Comparator.comparingDouble(Detection::score).reversed());
        List<Detection> out = new ArrayList<>();
        while (!rest.isEmpty()) {
            Detection top = rest.get(0);
            List<Detection> group = new ArrayList<>();
            List<Detection> keep = new ArrayList<>();
            for (Detection d : rest) (top.iou(d) > NMS_IOU ? group : keep).add(d);
            rest = keep;
            double wsum = 0, x0 = 0, y0 = 0, x1 = 0, y1 = 0;
            double[] kp = new double[12];
            for (Detection d : group) {
                double w = d.score();
                wsum += w;
                x0 += w * d.x0();
                y0 += w * d.y0();
                x1 += w * (d.x0() + d.width());
                y1 += w * (d.y0() + d.height());
                for (int k = 0; k < 12; k++) kp[k] += w * d.keypoints()[k];
            }
            for (int k = 0; k < 12; k++) kp[k] /= wsum;
            out.add(new Detection(x0 / wsum, y0 / wsum, (x1 - x0) / wsum, (y1 - y0) / wsum, kp, top.score()));
        }
        return out;
    }
}
