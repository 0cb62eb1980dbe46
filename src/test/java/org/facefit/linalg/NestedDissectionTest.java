package org.facefit.linalg;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.ejml.data.DMatrixSparseCSC;
import org.ejml.data.DMatrixSparseTriplet;
import org.ejml.ops.DConvertMatrixStruct;
import org.junit.jupiter.api.Test;

class NestedDissectionTest {
    private static long fill(DMatrixSparseCSC a, Ordering o) {
        SupernodalLu lu = new SupernodalLu(1);
        lu.precompute(new PermutedMatrix(a, o.order(a)).matrix());
        return lu.nonZeros();
    }

    @Test
    void gridFillIsFarBelowTheShuffledOrderAndNearMinimumDegree() {
        int nx = 70, ny = 60;
        int[] label = SparseSolverTest.shuffled(nx * ny, 4);
        DMatrixSparseCSC a = SparseSolverTest.grid(nx, ny, label);
        int[] p = new NestedDissection().order(a);
        assertTrue(Ordering.isPermutation(p, nx * ny));
        long nd = fill(a, new NestedDissection()), md = fill(a, new MinimumDegree()), natural = fill(a, Ordering.NATURAL);
        assertTrue(nd < natural / 4, "nested dissection " + nd + " against shuffled " + natural);
        assertTrue(nd < 1.5 * md, "nested dissection " + nd + " against minimum degree " + md);
    }

    @Test
    void disconnectedAndTinyGraphsGiveAPermutation() {
        // two grids side by side with no edge between them, plus isolated vertices
        int n = 2 * 30 * 30 + 5;
        DMatrixSparseTriplet t = new DMatrixSparseTriplet(n, n, 5 * n);
        for (int part = 0; part < 2; part++) {
            int base = part * 900;
            for (int y = 0; y < 30; y++) for (int x = 0; x < 30; x++) {
                int i = base + y * 30 + x;
                t.addItem(i, i, 5);
                if (x + 1 < 30) { t.addItem(i, i + 1, -1); t.addItem(i + 1, i, -1); }
                if (y + 1 < 30) { t.addItem(i, i + 30, -1); t.addItem(i + 30, i, -1); }
            }
        }
        for (int i = 1800; i < n; i++) t.addItem(i, i, 1);
        DMatrixSparseCSC a = DConvertMatrixStruct.convert(t, (DMatrixSparseCSC) null);
        assertTrue(Ordering.isPermutation(new NestedDissection(8).order(a), n));
        DMatrixSparseTriplet one = new DMatrixSparseTriplet(1, 1, 1);
        one.addItem(0, 0, 2);
        assertTrue(Ordering.isPermutation(new NestedDissection().order(DConvertMatrixStruct.convert(one, (DMatrixSparseCSC) null)), 1));
    }
}
