package org.facefit.ui.edit;

import java.awt.event.InputEvent;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.Map;
import java.util.Set;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.TexturePoint;

/**
 * The texture workspace's Point set tool: the texture points as a whole (texture pixels). Entering
 * selects every point. A drag from empty space draws a band that selects the points inside it (Shift:
 * adds them); a click on empty space selects all again; a click on a point adds or removes it. A drag
 * from a selected point moves the selection; with Shift it scales it about its centre, with Ctrl it
 * rotates it about its centre. A drag of one of the three anchor handles ({@link AnchorTriangle})
 * carries the selection by the affine map of the anchors: dragged onto the eyes and mouth of a new
 * photo, the points follow. Each gesture is one {@link PointSetEdit}; Escape during it puts the points back.
 */
public final class PointSetState extends EditState {
    /** A press this close to an anchor handle (as a multiple of the point pick radius) grabs it. */
    static final double ANCHOR_GRAB = 1.5;
    private enum Gesture { NONE, BAND, MOVE, SCALE, ROTATE, ANCHOR }

    private final Set<Integer> selected = new LinkedHashSet<>();
    private double[] anchors;
    private Gesture gesture = Gesture.NONE;
    private int anchor = -1, pressedPoint = -1;
    private boolean wasSelected, moved, addBand;
    private double pressX, pressY, centreX, centreY, bandX, bandY;
    private double[] anchorsAtPress;
    private final Map<Integer, double[]> start = new LinkedHashMap<>();
    private final Map<Integer, TexturePoint> before = new LinkedHashMap<>();

    public PointSetState(EditController c) {
        super(c);
        selectAll();
    }

    /** Selects every point and puts the anchors back to their defaults. */
    public void selectAll() {
        selected.clear();
        for (Correspondence c : controller.model().correspondences().all()) selected.add(c.id());
        resetAnchors();
        controller.changed();
    }

    private void resetAnchors() {
        anchors = selected.isEmpty() ? null
                : AnchorTriangle.defaultAnchors(controller.model().correspondences(), controller.model().contours(), selected);
    }

    /** The selected ids (a copy). */
    public Set<Integer> selected() {
        selected.retainAll(ids());
        return Set.copyOf(selected);
    }

    /** The anchor handles {x0, y0, x1, y1, x2, y2} in texture pixels, or null with no point. */
    public double[] anchors() { return anchors == null ? null : anchors.clone(); }

    /** The band being drawn {x0, y0, x1, y1}, or null. */
    public double[] band() { return gesture == Gesture.BAND ? new double[] {pressX, pressY, bandX, bandY} : null; }

    /**
     * Puts the anchors where a suggestion says the face is (a face detector, {@link AnchorSuggester}) and carries the
     * selection with them: one undoable edit.
     */
    public void moveAnchorsTo(double[] target, String what) {
        if (anchors == null || target == null || target.length != 6) return;
        capture();
        double[] from = anchors.clone();
        applyAffine(from, target);
        anchors = target.clone();
        finishGesture(what);
    }

    private Set<Integer> ids() {
        Set<Integer> s = new LinkedHashSet<>();
        for (Correspondence c : controller.model().correspondences().all()) s.add(c.id());
        return s;
    }

    @Override
    public void pressMouse(double x, double y, int clickCount, int modifiers) {
        selected.retainAll(ids());
        pressX = x;
        pressY = y;
        bandX = x;
        bandY = y;
        moved = false;
        anchor = anchorAt(x, y);
        if (anchor >= 0) {
            gesture = Gesture.ANCHOR;
            anchorsAtPress = anchors.clone();
            capture();
            return;
        }
        pressedPoint = controller.texturePointAt(x, y);
        if (pressedPoint < 0) {
            gesture = Gesture.BAND;
            addBand = (modifiers & InputEvent.SHIFT_DOWN_MASK) != 0;
            return;
        }
        wasSelected = selected.contains(pressedPoint);
        if (!wasSelected) selected.add(pressedPoint);
        boolean shift = (modifiers & InputEvent.SHIFT_DOWN_MASK) != 0, ctrl = (modifiers & InputEvent.CTRL_DOWN_MASK) != 0;
        gesture = shift ? Gesture.SCALE : ctrl ? Gesture.ROTATE : Gesture.MOVE;
        capture();
        controller.changed();
    }

    private int anchorAt(double x, double y) {
        if (anchors == null) return -1;
        double r = controller.texturePickRadius() * ANCHOR_GRAB;
        int best = -1;
        for (int k = 0; k < 3; k++) {
            double d = Math.hypot(anchors[2 * k] - x, anchors[2 * k + 1] - y);
            if (d <= r) {
                r = d;
                best = k;
            }
        }
        return best;
    }

    /** Records the selection's positions and centre at the start of a gesture. */
    private void capture() {
        start.clear();
        before.clear();
        double sx = 0, sy = 0;
        for (int id : selected) {
            TexturePoint p = controller.model().correspondences().byId(id).texture();
            start.put(id, new double[] {p.x(), p.y()});
            before.put(id, p);
            sx += p.x();
            sy += p.y();
        }
        centreX = selected.isEmpty() ? 0 : sx / selected.size();
        centreY = selected.isEmpty() ? 0 : sy / selected.size();
        controller.model().beginDrag();
    }

    @Override
    public boolean isDragging() { return gesture != Gesture.NONE; }

    @Override
    public void moveMouse(double x, double y, int modifiers) {
        if (gesture == Gesture.NONE) return;
        moved |= x != pressX || y != pressY;
        switch (gesture) {
            case BAND -> {
                bandX = x;
                bandY = y;
                controller.changed();
                return;
            }
            case MOVE -> transform(1, 0, x - pressX, y - pressY);
            case SCALE -> {
                double r0 = Math.hypot(pressX - centreX, pressY - centreY), r1 = Math.hypot(x - centreX, y - centreY);
                if (r0 > 0) transform(r1 / r0, 0, 0, 0);
            }
            case ROTATE -> transform(1, Math.atan2(y - centreY, x - centreX) - Math.atan2(pressY - centreY, pressX - centreX), 0, 0);
            case ANCHOR -> {
                double[] b = anchorsAtPress.clone();
                b[2 * anchor] = x;
                b[2 * anchor + 1] = y;
                if (AnchorTriangle.shape(b) < AnchorTriangle.MIN_SHAPE) return;
                anchors = b;
                applyAffine(anchorsAtPress, b);
            }
            default -> { }
        }
        controller.changed();
    }

    /** Scales by s and rotates by a about the centre, then translates by (dx, dy); the anchors follow. */
    private void transform(double s, double a, double dx, double dy) {
        double c = Math.cos(a) * s, n = Math.sin(a) * s;
        for (Map.Entry<Integer, double[]> e : start.entrySet()) {
            double px = e.getValue()[0] - centreX, py = e.getValue()[1] - centreY;
            move(e.getKey(), centreX + c * px - n * py + dx, centreY + n * px + c * py + dy);
        }
        if (anchorsAtPress == null) anchorsAtPress = anchors == null ? null : anchors.clone();
        if (anchorsAtPress != null) {
            double[] b = new double[6];
            for (int k = 0; k < 3; k++) {
                double px = anchorsAtPress[2 * k] - centreX, py = anchorsAtPress[2 * k + 1] - centreY;
                b[2 * k] = centreX + c * px - n * py + dx;
                b[2 * k + 1] = centreY + n * px + c * py + dy;
            }
            anchors = b;
        }
    }

    private void applyAffine(double[] from, double[] to) {
        Map<Integer, double[]> out = new LinkedHashMap<>();
        AnchorTriangle.carry(from, to, start, out);
        out.forEach((id, p) -> move(id, p[0], p[1]));
    }

    private void move(int id, double x, double y) {
        controller.model().moveTexturePoint(id, new TexturePoint(x, y));
    }

    @Override
    public void releaseMouse(double x, double y, int modifiers) {
        Gesture g = gesture;
        if (g == Gesture.NONE) return;
        if (g == Gesture.BAND) {
            gesture = Gesture.NONE;
            selectBand(x, y);
            return;
        }
        if (!moved) {
            if (g != Gesture.ANCHOR && wasSelected && pressedPoint >= 0) selected.remove(pressedPoint);
            gesture = Gesture.NONE;
            anchorsAtPress = null;
            if (g != Gesture.ANCHOR) resetAnchors();
            controller.model().endDrag();
            controller.changed();
            return;
        }
        finishGesture(switch (g) {
            case SCALE -> "Scale point set";
            case ROTATE -> "Rotate point set";
            case ANCHOR -> "Align point set by anchors";
            default -> "Move point set";
        });
    }

    private void selectBand(double x, double y) {
        double r = controller.texturePickRadius();
        if (Math.abs(x - pressX) <= r && Math.abs(y - pressY) <= r) {
            selectAll();
            return;
        }
        if (!addBand) selected.clear();
        double x0 = Math.min(x, pressX), x1 = Math.max(x, pressX), y0 = Math.min(y, pressY), y1 = Math.max(y, pressY);
        for (Correspondence c : controller.model().correspondences().all()) {
            double px = c.texture().x(), py = c.texture().y();
            if (px >= x0 && px <= x1 && py >= y0 && py <= y1) selected.add(c.id());
        }
        resetAnchors();
        controller.changed();
    }

    /** Ends a gesture that moved points: settles the map in the background, then posts one edit. */
    private void finishGesture(String name) {
        gesture = Gesture.NONE;
        anchorsAtPress = null;
        Map<Integer, TexturePoint> was = new LinkedHashMap<>(before), now = new LinkedHashMap<>();
        for (int id : was.keySet()) now.put(id, controller.model().correspondences().byId(id).texture());
        controller.endDragInBackground(() -> {
            if (!was.equals(now)) controller.post(new PointSetEdit(controller, name, was, now));
        });
    }

    @Override
    public void escape() {
        if (gesture == Gesture.NONE || gesture == Gesture.BAND) {
            gesture = Gesture.NONE;
            controller.changed();
            return;
        }
        before.forEach((id, p) -> controller.model().moveTexturePoint(id, p));
        gesture = Gesture.NONE;
        anchorsAtPress = null;
        resetAnchors();
        controller.endDragInBackground(() -> { });
    }
}
