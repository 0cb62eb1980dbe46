package org.facefit.ui.craft;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.GridLayout;
import java.util.function.Consumer;
import javax.swing.Action;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JTextArea;
import org.facefit.craft.PullMode;

/**
 * Craft mode's side panel: the mode chooser, the gesture buttons (undo, redo, reset, export), a help
 * line and the {@link AnthropometryPanel}.
 */
final class CraftPanel extends JPanel {
    static final int WIDTH = 360;
    private final JComboBox<PullMode> mode = new JComboBox<>(new PullMode[] {PullMode.WORKING_REGION, PullMode.REGIONAL,
        PullMode.GLOBAL, PullMode.NONE});
    private final JTextArea message = new JTextArea("Loading the face space…");
    private final AnthropometryPanel anthropometry = new AnthropometryPanel();
    private boolean quiet;

    CraftPanel(Action undo, Action redo, Action reset, Action export, Consumer<PullMode> modeChosen) {
        super(new BorderLayout(0, 6));
        setBorder(BorderFactory.createEmptyBorder(6, 6, 6, 6));
        setPreferredSize(new Dimension(WIDTH, 600));
        setMinimumSize(new Dimension(WIDTH, 200));
        mode.setName("craft.mode");
        mode.setToolTipText("How a pull is kept a face (paper §3.2): working region — only the pulled region, projected into its PCA"
                + " space; regional — half that, half the global fit, only the region changes; global — the change spreads to the"
                + " whole face through the global space; none — the Laplacian solve alone");
        mode.setRenderer(new javax.swing.DefaultListCellRenderer() {
            @Override
            public java.awt.Component getListCellRendererComponent(javax.swing.JList<?> l, Object v, int i, boolean s, boolean f) {
                return super.getListCellRendererComponent(l, v instanceof PullMode m ? CraftMenu.label(m) : v, i, s, f);
            }
        });
        mode.setSelectedItem(PullMode.GLOBAL);
        mode.addActionListener(e -> { if (!quiet) modeChosen.accept((PullMode) mode.getSelectedItem()); });
        JPanel top = new JPanel(new BorderLayout(6, 4));
        JLabel ml = new JLabel("Mode:");
        ml.setLabelFor(mode);
        top.add(ml, BorderLayout.WEST);
        top.add(mode, BorderLayout.CENTER);
        JPanel buttons = new JPanel(new GridLayout(2, 2, 4, 4));
        buttons.add(button(undo, "craft.undo", "Undo pull"));
        buttons.add(button(redo, "craft.redo", "Redo pull"));
        buttons.add(button(reset, "craft.reset", "Reset face"));
        buttons.add(button(export, "craft.export", "Export…"));
        top.add(buttons, BorderLayout.SOUTH);
        message.setName("craft.message");
        message.setLineWrap(true);
        message.setWrapStyleWord(true);
        message.setEditable(false);
        message.setOpaque(false);
        message.setRows(4);
        JPanel north = new JPanel(new BorderLayout(0, 6));
        north.add(top, BorderLayout.NORTH);
        north.add(message, BorderLayout.CENTER);
        add(north, BorderLayout.NORTH);
        add(anthropometry, BorderLayout.CENTER);
    }

    private static JButton button(Action a, String name, String text) {
        JButton b = new JButton(a);
        b.setName(name);
        b.setText(text);
        return b;
    }

    /** Shows {@code m} without telling the listener. */
    void selectMode(PullMode m) {
        quiet = true;
        mode.setSelectedItem(m);
        quiet = false;
    }

    void message(String s) { message.setText(s); }
    String messageText() { return message.getText(); }
    AnthropometryPanel anthropometry() { return anthropometry; }
    JComboBox<PullMode> modeChooser() { return mode; }
}
