package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.*;

import java.awt.Component;
import java.awt.Container;
import java.awt.Dialog;
import java.awt.EventQueue;
import java.awt.Frame;
import java.awt.Robot;
import java.awt.Window;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import javax.swing.AbstractButton;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JScrollBar;
import javax.swing.JSlider;
import javax.swing.JSpinner;
import javax.swing.MenuElement;
import org.facefit.settings.Settings;
import org.facefit.ui.teach.space.FaceSpaceDialog;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * Every control has a tooltip: the main window with the editor's panels (every mode's, shown or not), and
 * every window the menus open — the stepper, the compare window, the face-space lesson, the controls and
 * About pages, preferences, the export chooser, the scan and scan-fit dialogs, the messages window, Paint from
 * photo — and the main window again in Craft mode, are
 * walked component by component; a button, toggle, check box, radio button, combo box, slider or spinner
 * without a tooltip fails the test, named by its window and its place in the tree. The rule, not a list:
 * a control added later is checked the same way. The parts that the look and feel builds inside a combo
 * box, spinner or scroll bar belong to that control and are not checked on their own.
 */
@Tag("window")
class ToolTipsWindowTest {
    static final long TIMEOUT_S = 60;
    /** The menu entries that open a window, by their text. */
    static final List<String> OPENERS = List.of("Teaching stepper…", "Compare without / with templates…", "Face-space lesson…",
            "Keyboard and mouse controls", "About FaceFit", "Preferences…", "Export…", "Scan…", "Fit head to scan…", "Messages…",
            "Paint from photo…");
    /** Menu entries that change the main window's panels (walked with each one on). */
    static final List<String> MODES = List.of("Craft mode");

    static MainWindow window;
    static Robot robot;

    @BeforeAll
    static void open() throws Exception {
        robot = new Robot();
        window = MainWindowFixture.openMapped(TIMEOUT_S, robot);
    }

    @AfterAll
    static void close() throws Exception {
        EventQueue.invokeAndWait(() -> {
            for (Window w : Window.getWindows()) w.dispose();
        });
        System.clearProperty(Settings.THEME);
    }

    @Test
    void everyControlOfEveryWindowHasATooltip() throws Exception {
        List<Window> windows = new ArrayList<>();
        windows.add(window);
        for (String text : OPENERS) windows.add(openWith(text));
        List<String> missing = new ArrayList<>();
        int[] checked = new int[1];
        for (String mode : MODES) {
            JMenuItem item = OnEdt.call(() -> find(window.getJMenuBar(), mode));
            assertNotNull(item, "no menu entry " + mode);
            EventQueue.invokeAndWait(item::doClick);
            robot.waitForIdle();
            EventQueue.invokeAndWait(() -> walk(window, title(window) + " in " + mode, missing, checked));
            EventQueue.invokeAndWait(item::doClick);
            robot.waitForIdle();
        }
        EventQueue.invokeAndWait(() -> {
            for (Window w : windows) walk(w, title(w), missing, checked);
        });
        assertTrue(missing.isEmpty(), missing.size() + " of " + checked[0] + " controls have no tooltip:\n  " + String.join("\n  ", missing));
        assertTrue(checked[0] > OPENERS.size(), "only " + checked[0] + " controls found: the walk saw nothing");
    }

    /** Clicks the menu entry {@code text} (later on the event thread: it may open a modal window) and returns the window it opened. */
    private static Window openWith(String text) throws Exception {
        Set<Window> before = new LinkedHashSet<>(OnEdt.call(() -> showing()));
        JMenuItem item = OnEdt.call(() -> find(window.getJMenuBar(), text));
        assertNotNull(item, "no menu entry " + text);
        EventQueue.invokeLater(item::doClick);
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(TIMEOUT_S);
        while (true) {
            List<Window> now = OnEdt.call(ToolTipsWindowTest::showing);
            now.removeAll(before);
            if (!now.isEmpty()) {
                // The face-space lesson makes a slider per mode once its space is loaded.
                if (now.get(0) instanceof FaceSpaceDialog d) assertTrue(d.ready().await(TIMEOUT_S, TimeUnit.SECONDS), "no face space");
                return now.get(0);
            }
            assertTrue(System.nanoTime() < end, "\"" + text + "\" opened no window");
            robot.waitForIdle();
            robot.delay(20);
        }
    }

    private static List<Window> showing() {
        return new ArrayList<>(Arrays.stream(Window.getWindows()).filter(Window::isShowing).toList());
    }

    private static JMenuItem find(MenuElement e, String text) {
        if (e instanceof JMenuItem i && !(e instanceof JMenu) && text.equals(i.getText())) return i;
        for (MenuElement sub : e.getSubElements()) {
            JMenuItem f = find(sub, text);
            if (f != null) return f;
        }
        return null;
    }

    /** Event thread: every control under {@code c}, shown or hidden, that lacks a tooltip goes into {@code missing}. */
    static void walk(Component c, String path, List<String> missing, int[] checked) {
        if (c instanceof JMenuBar) return; // menu entries show their text and shortcut; they are not controls here
        if (isControl(c)) {
            checked[0]++;
            String tip = ((JComponent) c).getToolTipText();
            if (tip == null || tip.isBlank()) missing.add(path + " > " + describe(c));
            if (!(c instanceof AbstractButton)) return; // a combo's or spinner's own arrows and editor are part of it
        }
        if (c instanceof JScrollBar) return;
        if (c instanceof Container k) {
            for (Component child : k.getComponents()) walk(child, landmark(child) ? path + " > " + step(child) : path, missing, checked);
        }
    }

    static boolean isControl(Component c) {
        return (c instanceof AbstractButton && !(c instanceof JMenuItem)) || c instanceof JComboBox<?> || c instanceof JSlider
                || c instanceof JSpinner;
    }

    /** Whether a component names a place in the tree: it has a name, or it is one of FaceFit's own panels. */
    private static boolean landmark(Component c) {
        return !isControl(c) && (c.getName() != null && !c.getName().startsWith("null.")
                || c.getClass().getName().startsWith("org.facefit."));
    }

    private static String step(Component c) {
        return c.getClass().getSimpleName() + (c.getName() != null ? "[" + c.getName() + "]" : "");
    }

    private static String describe(Component c) {
        String text = c instanceof AbstractButton b ? b.getText() : null;
        String kind = c.getClass().getSimpleName().isEmpty() ? c.getClass().getSuperclass().getSimpleName() : c.getClass().getSimpleName();
        return kind + (text != null && !text.isEmpty() ? " \"" + text + "\"" : "") + (c.getName() != null ? " name=" + c.getName() : "");
    }

    private static String title(Window w) {
        if (w instanceof Frame f) return "\"" + f.getTitle() + "\"";
        if (w instanceof Dialog d) return "\"" + d.getTitle() + "\"";
        return w.getClass().getSimpleName();
    }
}
