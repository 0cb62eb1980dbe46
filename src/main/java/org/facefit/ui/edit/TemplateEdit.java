package org.facefit.ui.edit;

/** Template parameters changed (a drag or a spinner): undo/redo set them back and re-run the mapping. */
public final class TemplateEdit extends ControllerEdit<double[]> {
    private final String name;
    private final String template;

    public TemplateEdit(String name, EditController controller, String template, double[] before, double[] after) {
        super(controller, before.clone(), after.clone());
        this.name = name;
        this.template = template;
    }

    @Override
    protected void restore(double[] value, boolean forward) { controller().model().setTemplate(template, value); }

    public double[] before() { return beforeValue().clone(); }
    public double[] after() { return afterValue().clone(); }

    @Override
    public String getPresentationName() { return name; }
}
