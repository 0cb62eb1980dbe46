package org.facefit.mapping;

import java.util.ArrayList;
import java.util.List;
import org.facefit.mapping.MappingSession.Stage;
import org.facefit.mesh.Mesh;
import org.facefit.param.MeanValueWeights;
import org.facefit.quality.MappingQuality;
import org.facefit.quality.MappingQualityMeter;

/**
 * What a session reports about its current map, read-only: the quality of the shown or the linear
 * UVs ({@link MappingQualityMeter}: feature error against the controls' texture points, flips,
 * stretch, angle distortion), the {@link MappingSnapshot} of every stage's data, and the mean value
 * weights of one vertex (Floater 2003). The caller makes the map current first.
 */
final class MappingReport {
    private final Mesh mesh;
    private final FaceMap map;
    private final ShownMap shown;
    private final TemplateSet templates;
    private final StageClock clock;
    private final int width, height;

    MappingReport(Mesh mesh, FaceMap map, ShownMap shown, TemplateSet templates, StageClock clock, int width, int height) {
        this.mesh = mesh;
        this.map = map;
        this.shown = shown;
        this.templates = templates;
        this.clock = clock;
        this.width = width;
        this.height = height;
    }

    /** Quality of the shown UVs over {@code triangles}; timed as {@link Stage#QUALITY}. */
    MappingQuality quality(int[] triangles) {
        long t0 = System.nanoTime();
        MappingQuality q = MappingQualityMeter.measure(mesh.positions(), triangles, shown.uvs(), map.layout.controlVertex,
                map.controls, width, height);
        clock.timeSince(Stage.QUALITY, t0);
        return q;
    }

    /** Quality of the linear map (before the untangle stage), over all triangles or the face region's. */
    MappingQuality linearQuality(boolean faceOnly) {
        int[] triangles = faceOnly ? map.layout.region.triangles() : mesh.triangles();
        return MappingQualityMeter.measure(mesh.positions(), triangles, map.uv, map.layout.controlVertex, map.controls,
                width, height);
    }

    /** Every stage's data as copies. */
    MappingSnapshot snapshot(int templateSamples) {
        FaceLayout layout = map.layout;
        int[] controlIds = layout.controlIds;
        double[] controls = map.controls;
        double[] tex = new double[2 * controlIds.length];
        for (int k = 0; k < controlIds.length; k++) {
            tex[2 * k] = controls[2 * k] * width;
            tex[2 * k + 1] = (1 - controls[2 * k + 1]) * height;
        }
        List<MappingSnapshot.Contour> cs = new ArrayList<>();
        int base = 0;
        for (MappedContour cd : layout.contours) {
            int[] vs = cd.path().vertices();
            double[] p3 = new double[3 * vs.length];
            for (int k = 0; k < vs.length; k++) {
                p3[3 * k] = mesh.x(vs[k]);
                p3[3 * k + 1] = mesh.y(vs[k]);
                p3[3 * k + 2] = mesh.z(vs[k]);
            }
            double[] t2 = new double[2 * vs.length];
            for (int k = 0; k < vs.length; k++) {
                int a = base + cd.texture().featureA(k), b = base + cd.texture().featureB(k);
                double wb = cd.texture().weightB(k);
                t2[2 * k] = (1 - wb) * tex[2 * a] + wb * tex[2 * b];
                t2[2 * k + 1] = (1 - wb) * tex[2 * a + 1] + wb * tex[2 * b + 1];
            }
            cs.add(new MappingSnapshot.Contour(cd.contour().name().name(), vs, p3, t2, cd.path().featureIndices()));
            base += cd.contour().ids().size();
        }
        int[] outer = layout.outer;
        double[] poly = new double[2 * outer.length];
        for (int k = 0; k < outer.length; k++) {
            poly[2 * k] = map.flatUV[2 * outer[k]];
            poly[2 * k + 1] = map.flatUV[2 * outer[k] + 1];
        }
        return new MappingSnapshot(layout.controlVertex.clone(), controlIds.clone(), tex, List.copyOf(cs),
                layout.region.triangleIds(), poly, map.flatUV.clone(), shown.uvs().clone(), templates.sampledCurves(templateSamples));
    }

    /** The mean value weights (Floater 2003) of one vertex over its neighbours, on the current positions. */
    MappingSnapshot.VertexWeights meanValueWeights(int vertex) {
        if (vertex < 0 || vertex >= mesh.vertexCount()) {
            throw new IllegalArgumentException("vertex " + vertex + " is not one of the mesh's " + mesh.vertexCount());
        }
        MeanValueWeights w = new MeanValueWeights(mesh.positions(), mesh.triangles(), mesh.vertexCount(), new int[] {vertex});
        int r = w.rowOf(vertex);
        int a = w.rowStart(r), b = w.rowStart(r + 1);
        int[] nb = new int[b - a];
        double[] lam = new double[b - a];
        for (int q = a; q < b; q++) {
            nb[q - a] = w.neighbor(q);
            lam[q - a] = w.lambda(r, q);
        }
        return new MappingSnapshot.VertexWeights(vertex, nb, lam);
    }
}
