package org.facefit.ui.edit;

/**
 * {@link EditMode#TEMPLATE}, no button held: a press within {@link EditController#CURVE_PICK_RADIUS}
 * pixels of a projected template curve selects it and starts {@link DragTemplateState}. Where curves
 * lie on one another the one chosen in the Curve box wins ({@link EditController#curveForPress}).
 */
public final class PickTemplateState extends EditState {
    public PickTemplateState(EditController c) { super(c); }

    @Override
    public void pressMouse(double x, double y, int clickCount, int modifiers) {
        EditController.CurveHit hit = controller.curveForPress(x, y);
        if (hit == null) return;
        controller.setHover(null);
        controller.selectCurve(hit.template(), hit.curve());
        controller.setViewState(new DragTemplateState(controller, hit.template(), hit.curve(), x, y));
    }

    @Override
    public void deleteSelection() { controller.deleteSelection(); }
}
