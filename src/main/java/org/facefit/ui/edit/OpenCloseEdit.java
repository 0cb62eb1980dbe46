package org.facefit.ui.edit;

/** The mouth opened or closed (five curves or the middle ones merged, §4.4). */
public final class OpenCloseEdit extends ControllerEdit<double[]> {
    private final String template;
    private final boolean open;

    /** {@code before}/{@code after}: the parameters in the closed resp. open form they had. */
    public OpenCloseEdit(EditController controller, String template, boolean open, double[] before, double[] after) {
        super(controller, before.clone(), after.clone());
        this.template = template;
        this.open = open;
    }

    @Override
    protected void restore(double[] value, boolean forward) {
        controller().model().setOpen(template, forward == open);
        controller().model().setTemplate(template, value);
        controller().keepCurveSelectionValid();
    }

    @Override
    public String getPresentationName() { return (open ? "Open " : "Close ") + template; }
}
