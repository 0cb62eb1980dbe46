package org.facefit.ui.edit;

import java.awt.event.InputEvent;
import java.util.Arrays;
import org.facefit.curve.CurveFrame;
import org.facefit.curve.ParabolicCurve3D;
import org.facefit.template.FeatureTemplate;
import org.joml.Vector3d;
import org.joml.Vector3f;

/**
 * Dragging a template curve (FaceFit paper §4.4, Eq. 2). Every mouse move is one drag step of the
 * mapping ({@link EditModel#dragTemplate}: deform, re-flatten, remap), so mesh and texture follow live:
 * <ul>
 * <li>plain drag: the curve's {@code w} — its peak follows the mouse along the projection of the frame's
 *     y axis (up in the face plane);</li>
 * <li>the {@link DepthModifier} (Ctrl unless configured), or the depth toggle {@link EditController#depthDrag()}:
 *     {@code h}, the height out of the face:
 *     moving up by one pixel adds the model length one pixel spans at the peak;</li>
 * <li>Shift: {@code L}, the half-width, along the projected x axis, growing when the mouse moves away
 *     from the template centre.</li>
 * </ul>
 * The screen directions are taken once, at the press, so a drag is linear in the mouse motion.
 * Release posts exactly one {@link TemplateEdit}; Escape restores the parameters.
 *
 * <p>The steps go through {@link EditController#dragSteps()} (in the window a {@link DragWorker}: off the
 * event thread, newest mouse position wins); the curves drawn follow the mouse at once through a
 * preview copy of the template ({@link EditController#templateForDrawing}). Release waits for the
 * running step and applies the last position before {@code endDrag}.
 */
public final class DragTemplateState extends EditState {
    /** L never goes below this (decimetres). */
    static final double MIN_HALF_WIDTH = 1e-3;
    private final String template, curve;
    private final double[] start;
    private final double[] params, lastGood;
    private final int iL, iW, iH;
    /** Pixels per model unit along the frame's y and x axes on screen. */
    private final double syX, syY, sxX, sxY;
    private final double widthSign;
    private double lastX, lastY;
    private final DepthModifier depthKey = DepthModifier.current();
    /** The curves drawn during the drag: a copy of the template with the newest parameters (event thread). */
    private final FeatureTemplate preview;

    public DragTemplateState(EditController c, String template, String curve, double x, double y) {
        super(c);
        this.template = template;
        this.curve = curve;
        FeatureTemplate t = c.model().template(template);
        start = t.parameters();
        params = start.clone();
        lastGood = start.clone();
        iL = t.parameterNames().indexOf("L");
        iW = t.parameterNames().indexOf("w_" + curve);
        iH = t.parameterNames().indexOf("h_" + curve);
        if (iL < 0 || iW < 0 || iH < 0) {
            throw new IllegalArgumentException("template " + template + " has no parameters for curve " + curve);
        }
        ParabolicCurve3D cv = t.curve(curve);
        CurveFrame f = cv.frame();
        double[] peak = new double[3];
        f.toWorld(0, cv.w(), cv.h(), peak, 0);
        Vector3d yAxis = f.yAxis(new Vector3d()), xAxis = f.xAxis(new Vector3d()), centre = f.centre(new Vector3d());
        ViewPort v = c.view();
        Vector3f p0 = v.project(peak[0], peak[1], peak[2]);
        // The screen derivative of the projection, over a small step along each axis.
        double eps = 1e-3;
        Vector3f pye = v.project(peak[0] + eps * yAxis.x, peak[1] + eps * yAxis.y, peak[2] + eps * yAxis.z);
        Vector3f pxe = v.project(peak[0] + eps * xAxis.x, peak[1] + eps * xAxis.y, peak[2] + eps * xAxis.z);
        syX = (pye.x - p0.x) / eps;
        syY = (pye.y - p0.y) / eps;
        sxX = (pxe.x - p0.x) / eps;
        sxY = (pxe.y - p0.y) / eps;
        Vector3f pc = v.project(centre.x, centre.y, centre.z);
        widthSign = (x - pc.x) * sxX + (y - pc.y) * sxY >= 0 ? 1 : -1;
        lastX = x;
        lastY = y;
        preview = t.copy();
    }

    public String template() { return template; }
    public String curve() { return curve; }

    @Override
    public void enter() { controller.model().beginDrag(); }

    @Override
    public boolean isDragging() { return true; }

    @Override
    public void moveMouse(double x, double y, int modifiers) {
        double dx = x - lastX, dy = y - lastY;
        lastX = x;
        lastY = y;
        if (dx == 0 && dy == 0) return;
        if ((modifiers & InputEvent.SHIFT_DOWN_MASK) != 0) {
            double s2 = sxX * sxX + sxY * sxY;
            params[iL] = Math.max(MIN_HALF_WIDTH, params[iL] + widthSign * (dx * sxX + dy * sxY) / s2);
        } else if (depthKey.isDown(modifiers) || controller.depthDrag()) {
            params[iH] -= dy / Math.hypot(syX, syY);
        } else {
            params[iW] += (dx * syX + dy * syY) / (syX * syX + syY * syY);
        }
        double[] step = params.clone();
        try {
            preview.setParameters(step);
        } catch (IllegalArgumentException e) {
            System.arraycopy(lastGood, 0, params, 0, params.length);
            controller.report(e.getMessage());
            return;
        }
        controller.setTemplatePreview(template, preview);
        String[] failure = new String[1];
        controller.dragSteps().submit(() -> {
            try {
                controller.model().dragTemplate(template, step);
            } catch (IllegalArgumentException e) {
                failure[0] = e.getMessage();
            }
        }, () -> {
            if (failure[0] == null) {
                System.arraycopy(step, 0, lastGood, 0, step.length);
                controller.changed();
            } else {
                // A shape the deformation refuses: stay at the last accepted one.
                System.arraycopy(lastGood, 0, params, 0, params.length);
                preview.setParameters(lastGood.clone());
                controller.setTemplatePreview(template, preview);
                controller.report(failure[0]);
            }
        });
    }

    @Override
    public void releaseMouse(double x, double y, int modifiers) {
        controller.dragSteps().finish();
        controller.setTemplatePreview(template, null);
        controller.setViewState(controller.idleViewState());
        double[] end = params.clone();
        controller.endDragInBackground(() -> {
            if (!Arrays.equals(start, end)) {
                controller.post(new TemplateEdit("Drag " + template + " " + curve, controller, template, start, end));
            }
        });
    }

    @Override
    public void escape() {
        controller.dragSteps().finish();
        controller.setTemplatePreview(template, null);
        System.arraycopy(start, 0, params, 0, params.length);
        controller.model().dragTemplate(template, start);
        controller.setViewState(controller.idleViewState());
        controller.endDragInBackground(() -> { });
    }
}
