package org.facefit.scanner;

import java.io.IOException;
import java.util.function.Function;

/**
 * Stores the RANGE_PROFILE and TEXTURE_STRIP frames of a scan: each step kept the moment it arrives,
 * a repeated part kept as first received (a differing repeat warned of), steps of another scan's
 * shape warned of and dropped, progress reported when a step becomes complete.
 */
final class StepFrames {
    private final ScannerLine line;
    private final ScanListener listener;
    private final Function<String, ScannerException> fail;

    StepFrames(ScannerLine line, ScanListener listener, Function<String, ScannerException> fail) {
        this.line = line;
        this.listener = listener;
        this.fail = fail;
    }

    /** Stores the step part in {@code f} (a RANGE_PROFILE or TEXTURE_STRIP frame). */
    void store(Frame f, ScanStore store) throws ScannerException {
        try {
            boolean before;
            int step;
            if (f.type() == FrameType.RANGE_PROFILE) {
                Messages.RangeProfile r = Messages.RangeProfile.decode(f.payload());
                step = r.step();
                if (!stepFits(f, step, r.rows(), store)) return;
                before = store.isComplete(step);
                if (store.hasRange(step)) {
                    if (!java.util.Arrays.equals(store.range(step).encode(), r.encode())) {
                        line.warn(f, "step " + step + ": a second range profile that differs from the first; the first is kept");
                    }
                    return;
                }
                store.putRange(r);
            } else {
                Messages.TextureStrip t = Messages.TextureStrip.decode(f.payload());
                step = t.step();
                if (!stepFits(f, step, t.rows(), store)) return;
                before = store.isComplete(step);
                if (store.hasTexture(step)) {
                    if (!java.util.Arrays.equals(store.texture(step).encode(), t.encode())) {
                        line.warn(f, "step " + step + ": a second texture strip that differs from the first; the first is kept");
                    }
                    return;
                }
                store.putTexture(t);
            }
            if (!before && store.isComplete(step)) listener.progress(store.completeCount(), store.steps());
        } catch (ProtocolException e) {
            line.warn(f, e.getMessage());
        } catch (IOException e) {
            throw fail.apply("cannot write the scan to " + store.dir() + ": " + e.getMessage());
        }
    }

    private boolean stepFits(Frame f, int step, int rows, ScanStore store) {
        if (step >= store.steps() || rows != store.rows()) {
            line.warn(f, "step " + step + " with " + rows + " rows does not belong to this " + store.steps() + " x " + store.rows() + " scan");
            return false;
        }
        return true;
    }
}
