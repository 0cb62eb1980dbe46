package org.facefit.ui.craft;

import java.awt.BorderLayout;
import java.awt.CardLayout;
import java.awt.Component;
import java.awt.Container;
import java.util.function.Consumer;
import javax.swing.ButtonGroup;
import javax.swing.JPanel;
import javax.swing.JToggleButton;
import javax.swing.JToolBar;

/**
 * The main window's two workbenches as cards: what its content pane (a BorderLayout) showed in the centre and at the
 * east becomes the mapping card, Craft mode's view and panel the other card, and a tool bar at the north (Mapping,
 * Craft) switches them. Event thread only.
 */
final class WorkbenchCards {
    static final String MAPPING_CARD = "mapping", CRAFT_CARD = "craft";
    private final JPanel cards = new JPanel(new CardLayout());
    private final JPanel craftCard = new JPanel(new BorderLayout());
    private final JToggleButton mappingButton = new JToggleButton("Mapping"), craftButton = new JToggleButton("Craft");

    /** Rearranges {@code content} (the mapping card), {@code craftPanel} at the craft card's east; {@code active}: a button pressed. */
    WorkbenchCards(Container content, Component craftPanel, Consumer<Boolean> active) {
        BorderLayout layout = (BorderLayout) content.getLayout();
        JPanel mapping = new JPanel(new BorderLayout());
        for (String where : new String[] {BorderLayout.CENTER, BorderLayout.EAST}) {
            Component part = layout.getLayoutComponent(where);
            if (part != null) {
                content.remove(part);
                mapping.add(part, where);
            }
        }
        cards.add(mapping, MAPPING_CARD);
        cards.add(craftCard, CRAFT_CARD);
        craftCard.add(craftPanel, BorderLayout.EAST);
        content.add(cards, BorderLayout.CENTER);
        content.add(toolBar(active), BorderLayout.NORTH);
    }

    private JToolBar toolBar(Consumer<Boolean> active) {
        JToolBar bar = new JToolBar();
        bar.setName("main.toolbar");
        bar.setFloatable(false);
        ButtonGroup g = new ButtonGroup();
        mappingButton.setName("toolbar.mapping");
        mappingButton.setToolTipText("The mapping workbench: the head, the photo and the points between them");
        craftButton.setName("toolbar.craft");
        craftButton.setToolTipText("Craft mode: pull the standard face's contour curves into a face of your own (Shift: any point)");
        g.add(mappingButton);
        g.add(craftButton);
        mappingButton.setSelected(true);
        mappingButton.addActionListener(e -> active.accept(false));
        craftButton.addActionListener(e -> active.accept(true));
        bar.add(mappingButton);
        bar.add(craftButton);
        return bar;
    }

    /** Shows Craft mode's card ({@code true}) or the mapping workbench's. */
    void show(boolean craft) {
        ((CardLayout) cards.getLayout()).show(cards, craft ? CRAFT_CARD : MAPPING_CARD);
        (craft ? craftButton : mappingButton).setSelected(true);
    }

    /** Puts Craft mode's 3D view in the centre of its card. */
    void setCraftView(Component view) {
        craftCard.add(view, BorderLayout.CENTER);
        craftCard.revalidate();
    }
}
