package org.facefit.paint;

import java.util.concurrent.CancellationException;

/** Thrown out of a synthesis when its {@link AnalogyMonitor} asked to stop. */
public final class AnalogyCancelledException extends CancellationException {
    private static final long serialVersionUID = 1L;

    public AnalogyCancelledException() {
        super("painting cancelled");
    }
}
