package org.facefit.correspond;

import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.NoSuchElementException;
import java.util.Objects;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * The ordered, numbered list of correspondences of a project.
 *
 * <p>Ids are handed out in increasing order and never reused while the list lives, so a
 * {@link FeatureContour} may refer to them safely. Every change increments {@link #version()} and
 * is reported to the listeners after it has happened (on the calling thread).
 */
public final class Correspondences {
    /** What happened; {@code before} is null for an add, {@code after} is null for a remove. */
    public enum Kind { ADDED, CHANGED, MOVED_IN_ORDER, REMOVED, CLEARED }

    /** One change; {@code index} is the position in the order after the change (before it, for a removal). */
    public record Change(Kind kind, int index, Correspondence before, Correspondence after) {
    }

    /** Hears every change. */
    @FunctionalInterface
    public interface Listener {
        void changed(Correspondences source, Change change);
    }

    private final List<Correspondence> list = new ArrayList<>();
    private final List<Listener> listeners = new CopyOnWriteArrayList<>();
    /** Id to position in {@link #list}; rebuilt lazily after a change that shifts positions. */
    private final Map<Integer, Integer> positions = new HashMap<>();
    private boolean positionsValid = true;
    private int nextId;
    private long version;

    public int size() { return list.size(); }
    public boolean isEmpty() { return list.isEmpty(); }
    /** The i-th correspondence in order. */
    public Correspondence get(int index) { return list.get(index); }
    /** An unmodifiable snapshot of the order. */
    public List<Correspondence> all() { return Collections.unmodifiableList(new ArrayList<>(list)); }
    public long version() { return version; }
    /** The id the next {@link #add(SurfacePoint, TexturePoint, String)} will give. */
    public int nextId() { return nextId; }

    public void addListener(Listener l) { listeners.add(Objects.requireNonNull(l)); }
    public void removeListener(Listener l) { listeners.remove(l); }

    /** Position of the correspondence with this id in the order, or -1. */
    public int indexOf(int id) {
        if (!positionsValid) {
            positions.clear();
            for (int i = 0; i < list.size(); i++) positions.put(list.get(i).id(), i);
            positionsValid = true;
        }
        Integer i = positions.get(id);
        return i == null ? -1 : i;
    }

    public boolean contains(int id) { return indexOf(id) >= 0; }

    /** The correspondence with this id; throws {@link NoSuchElementException} if there is none. */
    public Correspondence byId(int id) {
        int i = indexOf(id);
        if (i < 0) throw new NoSuchElementException("no correspondence with id " + id);
        return list.get(i);
    }

    /** Appends a new correspondence with a fresh id. */
    public Correspondence add(SurfacePoint mesh, TexturePoint texture, String name) {
        Correspondence c = new Correspondence(nextId, mesh, texture, name);
        insert(list.size(), c);
        return c;
    }

    /**
     * Appends a correspondence that already has an id (loading a file, undoing a removal). The id
     * must be unused; later fresh ids are greater than it.
     */
    public void add(Correspondence c) { insert(list.size(), c); }

    /** Inserts a correspondence with its own (unused) id at {@code index}. */
    public void insert(int index, Correspondence c) {
        Objects.requireNonNull(c);
        if (contains(c.id())) throw new IllegalArgumentException("correspondence id " + c.id() + " is already in use");
        if (index < 0 || index > list.size()) throw new IndexOutOfBoundsException(index);
        list.add(index, c);
        if (index == list.size() - 1) positions.put(c.id(), index);
        else positionsValid = false;
        nextId = Math.max(nextId, c.id() + 1);
        fire(new Change(Kind.ADDED, index, null, c));
    }

    /** Moves the mesh point of correspondence {@code id}. */
    public Correspondence moveMeshPoint(int id, SurfacePoint p) { return replace(byId(id).withMesh(p)); }

    /** Moves the texture point of correspondence {@code id}. */
    public Correspondence moveTexturePoint(int id, TexturePoint p) { return replace(byId(id).withTexture(p)); }

    public Correspondence rename(int id, String name) { return replace(byId(id).withName(name)); }

    /** Replaces the correspondence that has the same id as {@code c}. */
    public Correspondence replace(Correspondence c) {
        int i = indexOf(c.id());
        if (i < 0) throw new NoSuchElementException("no correspondence with id " + c.id());
        Correspondence before = list.set(i, c);
        fire(new Change(Kind.CHANGED, i, before, c));
        return c;
    }

    /** Moves correspondence {@code id} to position {@code newIndex} of the order. */
    public void reorder(int id, int newIndex) {
        int i = indexOf(id);
        if (i < 0) throw new NoSuchElementException("no correspondence with id " + id);
        if (newIndex < 0 || newIndex >= list.size()) throw new IndexOutOfBoundsException(newIndex);
        Correspondence c = list.remove(i);
        list.add(newIndex, c);
        positionsValid = false;
        fire(new Change(Kind.MOVED_IN_ORDER, newIndex, c, c));
    }

    /** Removes correspondence {@code id}; returns it. */
    public Correspondence remove(int id) {
        int i = indexOf(id);
        if (i < 0) throw new NoSuchElementException("no correspondence with id " + id);
        Correspondence c = list.remove(i);
        positionsValid = false;
        fire(new Change(Kind.REMOVED, i, c, null));
        return c;
    }

    /** Removes all; ids keep counting up. */
    public void clear() {
        list.clear();
        positions.clear();
        positionsValid = true;
        fire(new Change(Kind.CLEARED, 0, null, null));
    }

    private void fire(Change change) {
        version++;
        for (Listener l : listeners) l.changed(this, change);
    }
}
