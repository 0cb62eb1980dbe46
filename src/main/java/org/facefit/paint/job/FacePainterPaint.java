package org.facefit.paint.job;

import java.util.ArrayList;
import java.util.List;
import org.facefit.paint.AnalogyMonitor;
import org.facefit.paint.ComponentPainting;
import org.facefit.paint.FacePainter;
import org.facefit.paint.FacePainting;
import org.facefit.paint.PaintOptions;

/** {@link FacePainter} behind {@link FacePaint}. */
final class FacePainterPaint implements FacePaint {
    @Override
    public String describe() {
        return "paint.FacePainter: ten components from the landmarks and the texture layout, structural portraits";
    }

    @Override
    public PaintedFace paint(PaintExample ex, PaintFace face, PaintSettings s, AnalogyMonitor monitor) {
        FacePainting p;
        try {
            p = FacePainter.paint(ex.photo(), ex.landmarks().xyz(), face.mesh(),
                    PaintOptions.defaults().withTextureSize(Math.min(PaintOptions.MAX_TEXTURE, s.textureSize())).withParams(s.analogy()),
                    monitor);
        } catch (org.facefit.paint.PaintInputException e) {
            throw new PaintInputException(ex.name() + ": " + e.getMessage());
        }
        List<PaintedFace.Component> cs = new ArrayList<>();
        for (ComponentPainting c : p.components()) {
            cs.add(new PaintedFace.Component(c.component().fileName(), p.photoMasks().widened(c.component()),
                    p.textureMasks().widened(c.component()), c.result(), c.millis()));
        }
        return new PaintedFace(p.texture(), p.mesh(), p.photoPortrait(), p.photo(), p.texturePortrait(), p.texture(), cs, 0);
    }
}
