package org.facefit.ui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.Toolkit;
import java.awt.datatransfer.StringSelection;
import java.awt.event.KeyEvent;
import java.awt.event.MouseEvent;
import java.util.List;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.KeyStroke;
import javax.swing.ListSelectionModel;

/**
 * A small non-modal window listing every warning of the last file read (each line names the file and,
 * where there is one, the line), with Copy (the selected lines, or all) and Close; Escape closes it.
 * One per main window: showing it again replaces the list.
 */
final class MessagesWindow extends JDialog {
    private final JLabel header = new JLabel(" ");
    /** Each line's tooltip is the whole line (a long path may not fit the width). */
    private final JList<String> list = new JList<>() {
        @Override
        public String getToolTipText(MouseEvent e) {
            int i = locationToIndex(e.getPoint());
            return i < 0 ? null : getModel().getElementAt(i);
        }
    };
    private List<String> lines = List.of();

    MessagesWindow(JFrame owner) {
        super(owner, "Messages", ModalityType.MODELESS);
        setName("messages");
        list.setName("messages.list");
        list.setToolTipText("");
        list.setSelectionMode(ListSelectionModel.MULTIPLE_INTERVAL_SELECTION);
        JButton copy = new JButton("Copy");
        copy.setName("messages.copy");
        copy.setToolTipText("Copy the selected lines (all lines when none is selected)");
        copy.addActionListener(e -> copy());
        JButton close = new JButton("Close");
        close.setName("messages.close");
        close.setToolTipText("Close this window (Esc); the messages are kept");
        close.addActionListener(e -> setVisible(false));
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT, 6, 0));
        buttons.add(copy);
        buttons.add(close);
        JPanel content = new JPanel(new BorderLayout(0, 8));
        content.setBorder(BorderFactory.createEmptyBorder(10, 10, 10, 10));
        header.setName("messages.header");
        content.add(header, BorderLayout.NORTH);
        JScrollPane scroll = new JScrollPane(list);
        scroll.setPreferredSize(new Dimension(820, 220));
        content.add(scroll, BorderLayout.CENTER);
        content.add(buttons, BorderLayout.SOUTH);
        setContentPane(content);
        getRootPane().setDefaultButton(close);
        getRootPane().registerKeyboardAction(e -> setVisible(false), KeyStroke.getKeyStroke(KeyEvent.VK_ESCAPE, 0),
                JComponent.WHEN_IN_FOCUSED_WINDOW);
        pack();
    }

    /** Shows {@code warnings} of {@code fileName} (empty: no file read yet), centred on the owner the first time. */
    void show(String fileName, List<String> warnings) {
        lines = List.copyOf(warnings);
        list.setListData(lines.toArray(new String[0]));
        String count = lines.size() == 1 ? "1 warning" : lines.size() + " warnings";
        if (fileName.isEmpty()) header.setText("No mesh file has been opened in this window yet");
        else if (lines.isEmpty()) header.setText("No warnings reading " + fileName);
        else header.setText(count + " reading " + fileName + ": it opened without the parts named here");
        setTitle(fileName.isEmpty() ? "Messages" : "Messages — " + fileName);
        if (!isVisible()) {
            setLocationRelativeTo(getOwner());
            setVisible(true);
        }
        toFront();
    }

    /** Shows every status-bar message of this session, oldest first (a click on the status bar's message). */
    void showLog(List<String> messages) {
        lines = List.copyOf(messages);
        list.setListData(lines.toArray(new String[0]));
        header.setText(lines.size() + " status message" + (lines.size() == 1 ? "" : "s") + " of this session, oldest first");
        setTitle("Messages — status bar");
        if (!isVisible()) {
            setLocationRelativeTo(getOwner());
            setVisible(true);
        }
        toFront();
        if (!lines.isEmpty()) list.ensureIndexIsVisible(lines.size() - 1);
    }

    /** The text Copy puts on the clipboard: the selected lines, or all when none is selected. */
    String copyText() {
        List<String> selected = list.getSelectedValuesList();
        return String.join("\n", selected.isEmpty() ? lines : selected);
    }

    private void copy() {
        StringSelection s = new StringSelection(copyText());
        Toolkit.getDefaultToolkit().getSystemClipboard().setContents(s, s);
    }

    List<String> lines() { return lines; }
}
