package org.facefit.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;

import org.junit.jupiter.api.Test;

class MeshTest {
    private static Mesh square() {
        return Mesh.of(new double[] {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, new int[] {0, 1, 2, 0, 2, 3});
    }

    @Test
    void countsAndAccessors() {
        Mesh m = square();
        assertEquals(4, m.vertexCount());
        assertEquals(2, m.triangleCount());
        assertEquals(1.0, m.x(2));
        assertEquals(3, m.vertex(1, 2));
        assertEquals(1, m.groups().size());
    }

    @Test
    void rejectsOutOfRangeIndices() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> Mesh.of(new double[] {0, 0, 0}, new int[] {0, 0, 1}));
        assertEquals("triangle 0 refers to vertex 1 of 1", e.getMessage());
    }

    @Test
    void perVertexTexCoordsUseTriangleIndices() {
        Mesh m = square();
        long before = m.texCoordsVersion();
        m.setTexCoords(new double[] {0, 0, 1, 0, 1, 1, 0, 1}, null);
        assertArrayEquals(m.triangles(), m.triangleTexCoords());
        assertEquals(before + 1, m.texCoordsVersion());
        assertThrows(IllegalArgumentException.class, () -> m.setTexCoords(new double[] {0, 0}, null));
        assertEquals(8, m.texCoords().length, "a rejected replacement leaves the old UVs");
    }

    @Test
    void copyIsDeep() {
        Mesh m = square();
        Mesh c = m.copy();
        c.positions()[0] = 5;
        assertEquals(0.0, m.positions()[0]);
    }
}
