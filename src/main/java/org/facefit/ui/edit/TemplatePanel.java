package org.facefit.ui.edit;

import java.awt.Component;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.util.List;
import javax.swing.BorderFactory;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import org.facefit.template.FeatureTemplate;

/**
 * Numeric fields for the selected template curve (§4.4 Eq. 2): L of the template, w and h of the curve;
 * an open/closed toggle for the mouth and the depth-drag toggle. Each committed change is one undoable edit.
 */
public final class TemplatePanel extends JPanel {
    /** Spinner step (decimetres): a tenth of a millimetre. */
    static final double STEP = 0.001;
    static final double LIMIT = 10;
    private final EditController controller;
    private final JComboBox<String> template = new JComboBox<>();
    private final JComboBox<String> curve = new JComboBox<>();
    private final JSpinner l = spinner(), w = spinner(), h = spinner();
    private final JCheckBox open = new JCheckBox("Open mouth");
    private final JCheckBox depth = new JCheckBox("Drag changes depth h (or hold " + DepthModifier.current().label() + ")");
    private boolean updating;

    public TemplatePanel(EditController controller) {
        super(new GridBagLayout());
        this.controller = controller;
        setBorder(BorderFactory.createTitledBorder("Template"));
        template.setToolTipText("The feature template to edit: the mouth or an eye");
        curve.setToolTipText("The template's curve that a drag on the head moves and the fields below show");
        l.setToolTipText("L: the template's half-width (model units); Shift+drag on the head changes it");
        w.setToolTipText("w: how far the selected curve rises above its ends (model units)");
        h.setToolTipText("h: how far the selected curve comes out of the face (model units); "
                + DepthModifier.current().label() + "+drag changes it");
        open.setToolTipText("The mouth's lips apart (open) or together; the mapping follows");
        depth.setToolTipText("A plain drag on a curve changes its depth h instead of w (for one-button mice and tablets)");
        row(0, "Template", template);
        row(1, "Curve", curve);
        row(2, "L (half-width)", l);
        row(3, "w (up)", w);
        row(4, "h (out)", h);
        GridBagConstraints c = constraints(0, 5);
        c.gridwidth = 2;
        add(open, c);
        c = constraints(0, 6);
        c.gridwidth = 2;
        add(depth, c);
        template.addActionListener(e -> {
            if (updating || template.getSelectedItem() == null) return;
            String t = (String) template.getSelectedItem();
            controller.selectCurve(t, controller.model().template(t).curveNames().get(0));
        });
        curve.addActionListener(e -> {
            if (updating || curve.getSelectedItem() == null) return;
            controller.selectCurve(controller.selectedTemplate(), (String) curve.getSelectedItem());
        });
        l.addChangeListener(e -> commit("L", l));
        w.addChangeListener(e -> commit("w_" + controller.selectedCurve(), w));
        h.addChangeListener(e -> commit("h_" + controller.selectedCurve(), h));
        open.addActionListener(e -> {
            if (!updating) controller.setOpen(controller.selectedTemplate(), open.isSelected());
        });
        depth.addActionListener(e -> controller.setDepthDrag(depth.isSelected()));
        controller.addListener(this::refresh);
        refresh();
    }

    private void commit(String parameter, JSpinner s) {
        if (updating || controller.selectedTemplate() == null) return;
        controller.setTemplateParameter(controller.selectedTemplate(), parameter, ((Number) s.getValue()).doubleValue());
    }

    /** Shows the controller's selected template and curve. */
    public void refresh() {
        updating = true;
        try {
            List<String> names = controller.model().templateNames();
            if (template.getItemCount() != names.size()) {
                template.removeAllItems();
                for (String n : names) template.addItem(n);
            }
            String t = controller.selectedTemplate();
            boolean any = t != null;
            for (Component c : getComponents()) c.setEnabled(any);
            if (!any) return;
            template.setSelectedItem(t);
            FeatureTemplate tpl = controller.model().template(t);
            List<String> curves = tpl.curveNames();
            boolean same = curve.getItemCount() == curves.size();
            for (int i = 0; same && i < curves.size(); i++) same = curves.get(i).equals(curve.getItemAt(i));
            if (!same) {
                curve.removeAllItems();
                for (String n : curves) curve.addItem(n);
            }
            String cv = curves.contains(controller.selectedCurve()) ? controller.selectedCurve() : curves.get(0);
            curve.setSelectedItem(cv);
            l.setValue(tpl.halfWidth());
            w.setValue(tpl.curve(cv).w());
            h.setValue(tpl.curve(cv).h());
            open.setEnabled(tpl.canClose());
            open.setSelected(controller.model().isOpen(t));
            depth.setSelected(controller.depthDrag());
        } finally {
            updating = false;
        }
    }

    JSpinner spinnerL() { return l; }
    JSpinner spinnerW() { return w; }
    JSpinner spinnerH() { return h; }
    JCheckBox openToggle() { return open; }

    private static JSpinner spinner() {
        JSpinner s = new JSpinner(new SpinnerNumberModel(0.0, -LIMIT, LIMIT, STEP));
        s.setEditor(new JSpinner.NumberEditor(s, "0.0000"));
        return s;
    }

    private void row(int y, String label, Component field) {
        add(new JLabel(label), constraints(0, y));
        GridBagConstraints c = constraints(1, y);
        c.weightx = 1;
        c.fill = GridBagConstraints.HORIZONTAL;
        add(field, c);
    }

    private static GridBagConstraints constraints(int x, int y) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridx = x;
        c.gridy = y;
        c.anchor = GridBagConstraints.WEST;
        c.insets = new Insets(2, 4, 2, 4);
        return c;
    }
}
