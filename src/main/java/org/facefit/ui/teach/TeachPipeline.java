package org.facefit.ui.teach;

import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

import org.facefit.correspond.ContourPath;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.Correspondences;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.TextureContour;
import org.facefit.data.EmbeddedData;
import org.facefit.imaging.Png;
import org.facefit.imaging.RgbImage;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.mesh.io.MeshIO;
import org.facefit.param.BarycentricMapper;
import org.facefit.param.BoundaryMapping;
import org.facefit.param.ContourInterpolation;
import org.facefit.param.HeadExtension;
import org.facefit.param.MeanValueWeights;
import org.facefit.param.MeshRegion;
import org.facefit.param.Parameterizer;
import org.facefit.project.Project;
import org.facefit.quality.MappingQuality;
import org.facefit.quality.MappingQualityMeter;

/**
 * Runs the mapping of the FaceFit paper §4.3 step by step on a project and keeps every
 * intermediate result as {@link TeachData}: feature points, contours interpolated by arc length,
 * the region flattened with mean value weights (Floater 2003) onto a circle, the barycentric
 * transfer of the flattened polygon to the texture polygon, the UVs and their quality.
 *
 * <p>Headless: no AWT, no GL. Calling order: {@link #load(Project)} (reads mesh and image),
 * {@link #compute(Mesh, RgbImage, Project, int)} (or {@link #compute(Project)} for both).
 */
public final class TeachPipeline {
    /** Radius of the circle the region border is pinned to, in the unit square (centre 0.5, 0.5). */
    public static final double FLAT_RADIUS = 0.5;

    private TeachPipeline() { }

    /** Mesh and texture of a project. */
    public record Inputs(Mesh mesh, RgbImage texture) {}

    /** Reads the project's mesh and texture (embedded or from files). */
    public static Inputs load(Project project) throws IOException {
        Mesh mesh = Project.EMBEDDED_HEAD.equals(project.meshSource())
                ? EmbeddedData.genericHead() : MeshIO.read(project.resolve(project.meshSource()));
        RgbImage image;
        if (Project.EMBEDDED_PORTRAIT.equals(project.textureSource())) {
            try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
                image = Png.read(in, EmbeddedData.PHOTO_PNG);
            }
        } else {
            image = Png.read(project.resolve(project.textureSource()));
        }
        return new Inputs(mesh, image);
    }

    /** {@link #load} then {@link #compute(Mesh, RgbImage, Project, int)} with the default vertex. */
    public static TeachData compute(Project project) throws IOException {
        Inputs in = load(project);
        return compute(in.mesh(), in.texture(), project, -1);
    }

    /**
     * @param chosenVertex the vertex whose weights and transfer are shown; −1 picks an interior
     *                     vertex of the region near the centre of the flattened disc
     * @throws IllegalArgumentException if the project has no FACE_BORDER contour
     */
    public static TeachData compute(Mesh mesh, RgbImage texture, Project project, int chosenVertex) {
        MeshTopology topo = MeshTopology.of(mesh);
        double[] pos = mesh.positions();
        Correspondences corrs = project.correspondences();
        List<TeachData.Feature> features = new ArrayList<>();
        for (Correspondence c : corrs.all()) {
            int v = c.mesh().nearestVertex(mesh);
            features.add(new TeachData.Feature(c.id(), c.name() == null ? "" : c.name(), v,
                    pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], c.texture().x(), c.texture().y()));
        }
        // (2) contours: mesh paths through the feature vertices, texture points by arc length
        List<TeachData.Contour> contours = new ArrayList<>();
        List<ContourPath> paths = new ArrayList<>();
        int border = -1;
        for (FeatureContour fc : project.contours()) {
            ContourPath path = ContourPath.of(mesh, topo, fc, corrs);
            double[] tex = TextureContour.of(path).points(fc, corrs);
            if (fc.name() == FeatureContour.Name.FACE_BORDER) border = contours.size();
            double[] s = path.arcLengths();
            contours.add(new TeachData.Contour(fc.name().name(), path.vertices(),
                    java.util.Arrays.copyOf(s, path.size()), tex, path.featureIndices()));
            paths.add(path);
        }
        if (border < 0) throw new IllegalArgumentException("the project has no FACE_BORDER contour to bound the mapped region");

        // (3) region inside the border, flattened: border on a circle by chord length, interior by mean value weights
        int[] borderLoop = contours.get(border).vertices();
        int seed = seedTriangle(mesh, contours, border, borderLoop);
        MeshRegion region = MeshRegion.floodFill(mesh, topo, List.of(borderLoop), seed);
        double[] circle = BoundaryMapping.toCircle(pos, borderLoop, 0.5, 0.5, FLAT_RADIUS);
        if (!sameDirection(region.outerLoop(pos), borderLoop)) {
            for (int k = 0; k < borderLoop.length; k++) circle[2 * k] = 1 - circle[2 * k];
        }
        Parameterizer param = new Parameterizer();
        param.precompute(pos, region, borderLoop);
        double[] flat = new double[2 * mesh.vertexCount()];
        param.solve(circle, flat);

        // (5) polygons: border + inner contours inside the region, controls = feature points
        List<int[]> loops = new ArrayList<>();
        List<int[]> controls = new ArrayList<>();
        List<TeachData.Contour> used = new ArrayList<>();
        loops.add(borderLoop);
        controls.add(contours.get(border).featureIndex());
        used.add(contours.get(border));
        for (int c = 0; c < contours.size(); c++) {
            if (c == border || !allIn(region, contours.get(c).vertices()) || !project.mapping().interpolateContours()) continue;
            loops.add(contours.get(c).vertices());
            controls.add(contours.get(c).featureIndex());
            used.add(contours.get(c));
        }
        ContourInterpolation interp = ContourInterpolation.chordLength(pos, loops, controls);
        double[] ctrlUV = new double[2 * interp.controlCount()];
        int k = 0;
        for (TeachData.Contour c : used) {
            for (int f : c.featureIndex()) {
                ctrlUV[2 * k] = c.texturePx()[2 * f] / texture.width();
                ctrlUV[2 * k + 1] = 1 - c.texturePx()[2 * f + 1] / texture.height();
                k++;
            }
        }
        BarycentricMapper mapper = BarycentricMapper.precompute(flat, region, loops, interp);
        double[] regionUV = new double[2 * mesh.vertexCount()];
        mapper.map(ctrlUV, regionUV);
        double[] uv = HeadExtension.extend(mesh, region, regionUV);

        // quality over the region, features = polygon control vertices
        int[] fv = new int[interp.controlCount()];
        k = 0;
        for (TeachData.Contour c : used) for (int f : c.featureIndex()) fv[k++] = c.vertices()[f];
        MappingQuality q = MappingQualityMeter.measure(pos, region.triangles(), uv, fv, ctrlUV, texture.width(), texture.height());

        int v = chosenVertex >= 0 ? chosenVertex : centralVertex(region, loops, flat);
        TeachData.VertexWeights w = weightsOf(pos, region, v);
        double[] texPolygon = interp.apply(ctrlUV);
        TeachData.Transfer tr = transferOf(v, flat, loops, texPolygon);
        return new TeachData(pos.clone(), mesh.triangles().clone(), texture, List.copyOf(features), List.copyOf(contours),
                border, region.triangleIds(), region.vertices(), flat, uv, q, w, tr);
    }

    /** The same data with another chosen vertex (must be {@link #isInterior}). */
    public static TeachData withVertex(TeachData d, int v) {
        if (!isInterior(d, v)) throw new IllegalArgumentException("vertex " + v + " is not an interior vertex of the region");
        Mesh mesh = Mesh.of(d.positions(), d.triangles());
        MeshRegion region = MeshRegion.of(mesh, d.regionTriangles());
        TeachData.Transfer old = d.transfer();
        List<int[]> loops = new ArrayList<>();
        int[] s = old.loopStarts();
        for (int l = 0; l + 1 < s.length; l++) loops.add(java.util.Arrays.copyOfRange(old.polygonVertices(), s[l], s[l + 1]));
        return new TeachData(d.positions(), d.triangles(), d.texture(), d.features(), d.contours(), d.borderIndex(),
                d.regionTriangles(), d.regionVertices(), d.flatUV(), d.uv(), d.quality(),
                weightsOf(d.positions(), region, v), transferOf(v, d.flatUV(), loops, old.texPolygon()));
    }

    /** Whether vertex v is inside the region and on none of its boundary loops (so it has a full mean-value row). */
    public static boolean isInterior(TeachData d, int v) {
        if (java.util.Arrays.binarySearch(d.regionVertices(), v) < 0) return false;
        for (TeachData.Contour c : d.contours()) for (int u : c.vertices()) if (u == v) return false;
        return true;
    }

    /** A triangle on the inner side of the border: one touching a vertex of another contour, else of the border's centroid-nearest vertex. */
    private static int seedTriangle(Mesh mesh, List<TeachData.Contour> contours, int border, int[] borderLoop) {
        int target = -1;
        for (int c = 0; c < contours.size() && target < 0; c++) if (c != border) target = contours.get(c).vertices()[0];
        if (target < 0) {
            // nearest vertex to the border's centroid
            double cx = 0, cy = 0, cz = 0;
            for (int v : borderLoop) { cx += mesh.x(v); cy += mesh.y(v); cz += mesh.z(v); }
            cx /= borderLoop.length; cy /= borderLoop.length; cz /= borderLoop.length;
            double best = Double.MAX_VALUE;
            for (int v = 0; v < mesh.vertexCount(); v++) {
                double d = sq(mesh.x(v) - cx) + sq(mesh.y(v) - cy) + sq(mesh.z(v) - cz);
                if (d < best) { best = d; target = v; }
            }
        }
        int[] t = mesh.triangles();
        for (int f = 0; f < t.length / 3; f++) if (t[3 * f] == target || t[3 * f + 1] == target || t[3 * f + 2] == target) return f;
        throw new IllegalArgumentException("no triangle touches vertex " + target);
    }

    private static double sq(double x) { return x * x; }

    private static boolean allIn(MeshRegion r, int[] vs) {
        for (int v : vs) if (!r.contains(v)) return false;
        return true;
    }

    /** Whether {@code b} runs around the same cycle in the same direction as {@code a}. */
    static boolean sameDirection(int[] a, int[] b) {
        int n = a.length;
        for (int i = 0; i < n; i++) {
            if (a[i] == b[0]) return a[(i + 1) % n] == b[1 % b.length];
        }
        return true;
    }

    private static int centralVertex(MeshRegion region, List<int[]> loops, double[] flat) {
        java.util.Set<Integer> onLoop = new java.util.HashSet<>();
        for (int[] l : loops) for (int v : l) onLoop.add(v);
        for (int[] l : region.boundaryLoops()) for (int v : l) onLoop.add(v);
        int best = -1;
        double bestD = Double.MAX_VALUE;
        for (int v : region.vertices()) {
            if (onLoop.contains(v)) continue;
            double d = sq(flat[2 * v] - 0.5) + sq(flat[2 * v + 1] - 0.5);
            if (d < bestD) { bestD = d; best = v; }
        }
        return best;
    }

    /**
     * The mean value weights of interior vertex v over the region's triangles, its ring in fan order,
     * with the 3D angles (Floater 2003, Eq. 5.1).
     */
    public static TeachData.VertexWeights weightsOf(double[] pos, MeshRegion region, int v) {
        int[] tris = region.triangles();
        List<int[]> fan = new ArrayList<>();
        for (int f = 0; f < tris.length / 3; f++) {
            for (int c = 0; c < 3; c++) {
                if (tris[3 * f + c] == v) fan.add(new int[] {tris[3 * f + (c + 1) % 3], tris[3 * f + (c + 2) % 3]});
            }
        }
        if (fan.isEmpty()) throw new IllegalArgumentException("vertex " + v + " is not in the region");
        // order the fan: next triangle starts where this one ends
        int[] ring = new int[fan.size()];
        int[] first = fan.remove(0);
        ring[0] = first[0];
        int cur = first[1];
        for (int j = 1; j < ring.length; j++) {
            ring[j] = cur;
            int found = -1;
            for (int q = 0; q < fan.size(); q++) if (fan.get(q)[0] == cur) { found = q; break; }
            if (found < 0) throw new IllegalArgumentException("vertex " + v + " is on a boundary (open fan)");
            cur = fan.remove(found)[1];
        }
        int n = ring.length;
        double[] ang = new double[n], len = new double[n], w = new double[n], lam = new double[n];
        for (int j = 0; j < n; j++) {
            len[j] = dist(pos, v, ring[j]);
            ang[j] = angle(pos, v, ring[j], ring[(j + 1) % n]);
        }
        double sum = 0;
        for (int j = 0; j < n; j++) {
            w[j] = (Math.tan(ang[(j + n - 1) % n] / 2) + Math.tan(ang[j] / 2)) / len[j];
            sum += w[j];
        }
        for (int j = 0; j < n; j++) lam[j] = w[j] / sum;
        // cross-check with the library's weights (same formula, independent code)
        MeanValueWeights mv = new MeanValueWeights(pos, tris, region.meshVertexCount(), new int[] {v});
        int r = mv.rowOf(v);
        for (int q = mv.rowStart(r); q < mv.rowStart(r + 1); q++) {
            int j = indexOf(ring, mv.neighbor(q));
            if (j < 0 || Math.abs(mv.lambda(r, q) - lam[j]) > 1e-9) {
                throw new IllegalStateException("mean value weights of vertex " + v + " disagree with param.MeanValueWeights");
            }
        }
        return new TeachData.VertexWeights(v, ring, ang, len, w, lam);
    }

    /** Mean value coordinates (Hormann–Floater 2006) of the flattened vertex w.r.t. the flattened loops, applied to the texture polygon. */
    static TeachData.Transfer transferOf(int v, double[] flat, List<int[]> loops, double[] texPolygon) {
        int total = 0;
        int[] starts = new int[loops.size() + 1];
        for (int l = 0; l < loops.size(); l++) { starts[l] = total; total += loops.get(l).length; }
        starts[loops.size()] = total;
        double[] fp = new double[2 * total];
        for (int l = 0; l < loops.size(); l++) {
            int[] loop = loops.get(l);
            for (int k = 0; k < loop.length; k++) {
                fp[2 * (starts[l] + k)] = flat[2 * loop[k]];
                fp[2 * (starts[l] + k) + 1] = flat[2 * loop[k] + 1];
            }
        }
        double x = flat[2 * v], y = flat[2 * v + 1];
        // orientation: outer loop (largest |area|) counter-clockwise, holes clockwise; the weights'
        // signs follow the orientation, so flip the signed half-angle tangents of misoriented loops
        int outer = 0;
        double outerArea = -1;
        double[] area = new double[loops.size()];
        for (int l = 0; l < loops.size(); l++) {
            area[l] = BoundaryMapping.signedArea(java.util.Arrays.copyOfRange(fp, 2 * starts[l], 2 * starts[l + 1]));
            if (Math.abs(area[l]) > outerArea) { outerArea = Math.abs(area[l]); outer = l; }
        }
        double[] mu = new double[total];
        double sum = 0;
        for (int l = 0; l < loops.size(); l++) {
            double sign = ((l == outer) == (area[l] > 0)) ? 1 : -1;
            int n = starts[l + 1] - starts[l], b = starts[l];
            for (int k = 0; k < n; k++) {
                int prev = b + (k + n - 1) % n, at = b + k, next = b + (k + 1) % n;
                double r = Math.hypot(fp[2 * at] - x, fp[2 * at + 1] - y);
                double wk = sign * (halfTan(fp, prev, at, x, y) + halfTan(fp, at, next, x, y)) / r;
                mu[at] = wk;
                sum += wk;
            }
        }
        double u = 0, vv = 0;
        for (int p = 0; p < total; p++) {
            mu[p] /= sum;
            u += mu[p] * texPolygon[2 * p];
            vv += mu[p] * texPolygon[2 * p + 1];
        }
        int[] ids = new int[total];
        for (int l = 0; l < loops.size(); l++) System.arraycopy(loops.get(l), 0, ids, starts[l], loops.get(l).length);
        return new TeachData.Transfer(v, new double[] {x, y}, fp, texPolygon.clone(), ids, starts, mu, new double[] {u, vv});
    }

    /** tan(α/2) of the signed angle at (x, y) from polygon vertex i to j. */
    private static double halfTan(double[] p, int i, int j, double x, double y) {
        double ax = p[2 * i] - x, ay = p[2 * i + 1] - y, bx = p[2 * j] - x, by = p[2 * j + 1] - y;
        return (ax * by - ay * bx) / (Math.hypot(ax, ay) * Math.hypot(bx, by) + ax * bx + ay * by);
    }

    private static int indexOf(int[] a, int x) {
        for (int i = 0; i < a.length; i++) if (a[i] == x) return i;
        return -1;
    }

    private static double dist(double[] p, int a, int b) {
        return Math.sqrt(sq(p[3 * a] - p[3 * b]) + sq(p[3 * a + 1] - p[3 * b + 1]) + sq(p[3 * a + 2] - p[3 * b + 2]));
    }

    private static double angle(double[] p, int o, int a, int b) {
        double ax = p[3 * a] - p[3 * o], ay = p[3 * a + 1] - p[3 * o + 1], az = p[3 * a + 2] - p[3 * o + 2];
        double bx = p[3 * b] - p[3 * o], by = p[3 * b + 1] - p[3 * o + 1], bz = p[3 * b + 2] - p[3 * o + 2];
        double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
        return Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz);
    }

    static Optional<TeachData.Contour> contour(TeachData d, String name) {
        return d.contours().stream().filter(c -> c.name().equals(name)).findFirst();
    }
}
