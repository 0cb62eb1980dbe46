package org.facefit.correspond;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.List;
import java.util.NoSuchElementException;
import org.junit.jupiter.api.Test;

class CorrespondencesTest {
    @Test
    void idsCountUpAndAreNotReused() {
        Correspondences cs = new Correspondences();
        Correspondence a = cs.add(SurfacePoint.ofVertex(1), new TexturePoint(1, 2), "en_l");
        Correspondence b = cs.add(SurfacePoint.ofVertex(2), new TexturePoint(3, 4), null);
        assertEquals(0, a.id());
        assertEquals(1, b.id());
        cs.remove(b.id());
        assertEquals(2, cs.add(SurfacePoint.ofVertex(3), new TexturePoint(0, 0), "").id());
        assertNull(cs.byId(2).name(), "a blank name is no name");
    }

    @Test
    void everyChangeBumpsTheVersionAndReachesListeners() {
        Correspondences cs = new Correspondences();
        List<Correspondences.Kind> heard = new ArrayList<>();
        cs.addListener((src, ch) -> heard.add(ch.kind()));
        Correspondence a = cs.add(SurfacePoint.ofVertex(1), new TexturePoint(1, 2), null);
        cs.add(SurfacePoint.ofVertex(5), new TexturePoint(1, 2), null);
        cs.moveTexturePoint(a.id(), new TexturePoint(7, 8));
        cs.moveMeshPoint(a.id(), SurfacePoint.onTriangle(3, 0.2, 0.3, 0.5));
        cs.reorder(a.id(), 1);
        cs.remove(a.id());
        assertEquals(6, cs.version());
        assertEquals(List.of(Correspondences.Kind.ADDED, Correspondences.Kind.ADDED, Correspondences.Kind.CHANGED,
                Correspondences.Kind.CHANGED, Correspondences.Kind.MOVED_IN_ORDER, Correspondences.Kind.REMOVED), heard);
        assertEquals(1, cs.size());
        assertEquals(1, cs.get(0).id());
    }

    @Test
    void badInputIsRefused() {
        Correspondences cs = new Correspondences();
        cs.add(new Correspondence(4, SurfacePoint.ofVertex(0), new TexturePoint(0, 0), null));
        assertEquals(5, cs.nextId());
        assertThrows(IllegalArgumentException.class, () -> cs.add(new Correspondence(4, SurfacePoint.ofVertex(0), new TexturePoint(0, 0), null)));
        assertThrows(NoSuchElementException.class, () -> cs.remove(9));
        assertThrows(IllegalArgumentException.class, () -> SurfacePoint.onTriangle(0, 0.5, 0.5, 0.5));
        assertThrows(IllegalArgumentException.class, () -> new TexturePoint(Double.NaN, 0));
    }
}
