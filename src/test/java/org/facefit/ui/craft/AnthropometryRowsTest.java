package org.facefit.ui.craft;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.anthropometry.AnthropometryReport;
import org.facefit.anthropometry.AnthropometryTable;
import org.facefit.anthropometry.ConstraintSet;
import org.facefit.anthropometry.FaceMeasurer;
import org.facefit.anthropometry.SourceSet;
import org.facefit.craft.CraftOptions;
import org.facefit.craft.CraftSession;
import org.facefit.craft.PullMode;
import org.facefit.facespace.ReferenceModel;
import org.junit.jupiter.api.Test;

/**
 * The anthropometry panel's rows: one per measurement and proportion, the out-of-norm ones those with
 * |z| beyond 2; pulling the left mouth corner ch_l 10 mm outwards (no FAE, no face space) puts the
 * mouth width ch-ch beyond +2 SD and its landmarks among the marked ones.
 */
class AnthropometryRowsTest {
    /** The pull, mesh units (decimetres): 10 mm to the subject's left, about 3 SD of the mouth width. */
    static final double PULL_OUT = 0.10;

    @Test
    void rowsFlagExactlyTheValuesBeyondTwoSdAndFollowAPull() {
        ReferenceModel ref = ReferenceModel.embedded();
        ConstraintSet norms = AnthropometryTable.embedded().constraintSet(SourceSet.WEINBERG_2016, "F");
        FaceMeasurer measurer = new FaceMeasurer(norms, CraftResources.MM_PER_UNIT);
        CraftSession s = new CraftSession(ref, null, null, CraftOptions.defaults());
        AnthropometryRows rows = new AnthropometryRows();
        AnthropometryReport before = measurer.measure(s.positions(), ref.landmarks());
        rows.show(before);
        assertEquals(before.measurements().size() + before.proportions().size(), rows.getRowCount());
        int beyond = 0;
        for (int i = 0; i < rows.getRowCount(); i++) {
            AnthropometryRows.Row r = rows.row(i);
            assertEquals(Math.abs(r.z()) > AnthropometryRows.LIMIT, r.outOfNorm(), r.id());
            if (r.outOfNorm()) beyond++;
        }
        assertEquals(beyond, rows.counts()[1]);
        assertFalse(rowById(rows, "ch-ch").outOfNorm(), "the standard face's mouth width is within the norm");

        s.beginVertexPull(ref.landmarks().get("ch_l"), PullMode.NONE);
        s.drag(PULL_OUT, 0, 0);
        s.endPull();
        rows.show(measurer.measure(s.positions(), ref.landmarks()));
        AnthropometryRows.Row width = rowById(rows, "ch-ch");
        assertTrue(width.outOfNorm() && width.z() > AnthropometryRows.LIMIT, "ch-ch z = " + width.z());
        assertTrue(rows.outOfNormLandmarks().containsAll(width.landmarks()));
    }

    private static AnthropometryRows.Row rowById(AnthropometryRows rows, String id) {
        for (int i = 0; i < rows.getRowCount(); i++) if (rows.row(i).id().equals(id)) return rows.row(i);
        throw new AssertionError("no row " + id);
    }
}
