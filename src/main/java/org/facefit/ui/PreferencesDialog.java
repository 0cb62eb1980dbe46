package org.facefit.ui;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import org.facefit.ui.doc.DocumentPrefs;
import org.facefit.ui.doc.EscapeCloses;
import org.facefit.ui.doc.UserPrefs;

/**
 * File → Preferences…: the mesh files' length unit, the depth modifier of a template drag, the
 * autosave interval and how many recent files the menu lists ({@link UserPrefs}, {@link DocumentPrefs}).
 * OK stores them; the autosave interval applies from the next start. Escape or Cancel leaves them.
 */
final class PreferencesDialog extends JDialog {
    final JComboBox<UserPrefs.Units> units = new JComboBox<>(UserPrefs.Units.values());
    final JComboBox<String> depth = new JComboBox<>(UserPrefs.DEPTH_MODIFIERS.toArray(String[]::new));
    final JSpinner autosave = new JSpinner(new SpinnerNumberModel(DocumentPrefs.autosaveSeconds(), 1, 3600, 5));
    final JSpinner recent = new JSpinner(new SpinnerNumberModel(UserPrefs.recentCount(), 1, UserPrefs.MAX_RECENT, 1));
    final JButton ok = new JButton("OK");

    private PreferencesDialog(MainWindow owner) {
        super(owner, "Preferences", ModalityType.MODELESS);
        setName("preferences");
        units.setSelectedItem(UserPrefs.units());
        depth.setSelectedItem(UserPrefs.depthModifier());
        units.setToolTipText("The length unit of mesh files: sizes in the status bar are shown in millimetres from it");
        depth.setToolTipText("Hold this while dragging a template curve to change its depth h "
                + "(Alt+drag moves the window on many Linux desktops)");
        autosave.setToolTipText("Seconds between recovery copies of unsaved work (from the next start)");
        recent.setToolTipText("How many files File → Recent files lists");
        JPanel form = new JPanel(new GridBagLayout());
        form.setBorder(BorderFactory.createEmptyBorder(10, 12, 4, 12));
        add(form, 0, "Mesh units", units);
        add(form, 1, "Depth modifier (template drag)", depth);
        add(form, 2, "Autosave interval (s)", autosave);
        add(form, 3, "Recent files listed", recent);
        JButton cancel = new JButton("Cancel");
        ok.setToolTipText("Keep these preferences");
        cancel.setToolTipText("Close without changing anything (Escape)");
        ok.addActionListener(e -> {
            store();
            owner.fileMenu().refreshRecent();
            owner.status().message("Preferences saved");
            dispose();
        });
        cancel.addActionListener(e -> dispose());
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT));
        buttons.add(ok);
        buttons.add(cancel);
        getContentPane().add(form, BorderLayout.CENTER);
        getContentPane().add(buttons, BorderLayout.SOUTH);
        getRootPane().setDefaultButton(ok);
        EscapeCloses.install(this);
        pack();
        setLocationRelativeTo(owner);
    }

    private static void add(JPanel form, int row, String label, JComponent field) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridy = row;
        c.insets = new Insets(3, 3, 3, 8);
        c.anchor = GridBagConstraints.WEST;
        JLabel l = new JLabel(label);
        l.setLabelFor(field);
        l.setToolTipText(field.getToolTipText());
        form.add(l, c);
        c.gridx = 1;
        c.fill = GridBagConstraints.HORIZONTAL;
        c.weightx = 1;
        form.add(field, c);
    }

    void store() {
        UserPrefs.setUnits((UserPrefs.Units) units.getSelectedItem());
        UserPrefs.setDepthModifier((String) depth.getSelectedItem());
        DocumentPrefs.setAutosaveSeconds((Integer) autosave.getValue());
        UserPrefs.setRecentCount((Integer) recent.getValue());
    }

    static PreferencesDialog show(MainWindow owner) {
        PreferencesDialog d = new PreferencesDialog(owner);
        d.setVisible(true);
        return d;
    }
}
