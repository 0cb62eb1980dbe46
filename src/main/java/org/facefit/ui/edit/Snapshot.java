package org.facefit.ui.edit;

import java.util.List;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;

/** The correspondences and contours at one moment (immutable records), for undo. */
public record Snapshot(List<Correspondence> correspondences, List<FeatureContour> contours) {
    public Snapshot {
        correspondences = List.copyOf(correspondences);
        contours = List.copyOf(contours);
    }

    public static Snapshot of(EditModel m) {
        return new Snapshot(m.correspondences().all(), m.contours());
    }

    public void restoreInto(EditModel m) {
        m.restore(correspondences, contours);
    }
}
