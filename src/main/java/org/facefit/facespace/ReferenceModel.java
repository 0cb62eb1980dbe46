package org.facefit.facespace;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.Arrays;
import java.util.Collections;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.Map;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;

/**
 * The reference (standard) face of the paper's §2: the embedded generic head with its eight
 * {@link ContourCurve}s as vertex chains, the Farkas landmarks the anthropometric constraints use
 * (code → vertex id) and the {@link FaceRegion}s of the two-level hierarchy as vertex sets. Read from
 * {@value #RESOURCE} (described, with renders, in docs/facespace.md).
 */
public final class ReferenceModel {
    public static final String RESOURCE = "/org/facefit/data/facespace/reference.json";
    public static final String FORMAT = "facefit-reference-face";
    public static final int VERSION = 1;

    private final Mesh mesh;
    private final Map<String, Integer> landmarks;
    private final EnumMap<ContourCurve, int[]> curves;
    private final EnumMap<FaceRegion, int[]> regions;
    private final EnumMap<FaceRegion, RegionSupport> supports = new EnumMap<>(FaceRegion.class);
    private MeshTopology topology;

    ReferenceModel(Mesh mesh, Map<String, Integer> landmarks, EnumMap<ContourCurve, int[]> curves, EnumMap<FaceRegion, int[]> regions) {
        this.mesh = mesh;
        this.landmarks = Collections.unmodifiableMap(new LinkedHashMap<>(landmarks));
        this.curves = curves;
        this.regions = regions;
    }

    /** The bundled reference face on a fresh copy of the embedded head. */
    public static ReferenceModel embedded() {
        try (InputStream in = EmbeddedData.open(RESOURCE)) {
            return read(in, RESOURCE, EmbeddedData.genericHead());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Reads a reference file for the given mesh; every vertex id is checked against it. */
    public static ReferenceModel read(InputStream in, String name, Mesh mesh) throws IOException {
        JsonNode root = new ObjectMapper().readTree(in);
        if (!FORMAT.equals(root.path("format").asText())) throw new IOException(name + ": not a " + FORMAT + " file");
        if (root.path("version").asInt() != VERSION) throw new IOException(name + ": unsupported version " + root.path("version"));
        Map<String, Integer> lm = new LinkedHashMap<>();
        for (Map.Entry<String, JsonNode> e : root.path("landmarks").properties()) {
            lm.put(e.getKey(), vertex(e.getValue(), mesh, name, "landmark " + e.getKey()));
        }
        EnumMap<ContourCurve, int[]> cs = new EnumMap<>(ContourCurve.class);
        for (ContourCurve c : ContourCurve.values()) {
            JsonNode vs = root.path("curves").path(c.name()).path("vertices");
            if (vs.size() < 2) throw new IOException(name + ": curve " + c + " is missing or has fewer than 2 vertices");
            cs.put(c, ids(vs, mesh, name, "curve " + c));
        }
        EnumMap<FaceRegion, int[]> rs = new EnumMap<>(FaceRegion.class);
        for (FaceRegion r : FaceRegion.values()) {
            JsonNode vs = root.path("regions").path(r.name());
            if (vs.size() < 1) throw new IOException(name + ": region " + r + " is missing or empty");
            rs.put(r, ids(vs, mesh, name, "region " + r));
        }
        return new ReferenceModel(mesh, lm, cs, rs);
    }

    private static int[] ids(JsonNode vs, Mesh mesh, String name, String what) throws IOException {
        int[] a = new int[vs.size()];
        for (int i = 0; i < a.length; i++) a[i] = vertex(vs.get(i), mesh, name, what);
        return a;
    }

    private static int vertex(JsonNode n, Mesh mesh, String name, String what) throws IOException {
        if (!n.canConvertToInt() || n.intValue() < 0 || n.intValue() >= mesh.vertexCount()) {
            throw new IOException(name + ": " + what + ": " + n + " is not a vertex of the " + mesh.vertexCount() + "-vertex mesh");
        }
        return n.intValue();
    }

    /** The reference mesh (its positions are the reference face). */
    public Mesh mesh() { return mesh; }

    /** Farkas landmark code → vertex id. */
    public Map<String, Integer> landmarks() { return landmarks; }

    /** A curve's vertex chain (a copy). */
    public int[] curve(ContourCurve c) { return curves.get(c).clone(); }

    /**
     * A region's own vertices, ascending (a copy): the disjoint segmentation of docs/facespace.md,
     * drawn in the region pictures. Its PCA space covers the wider {@link #regionSupport}.
     */
    public int[] region(FaceRegion r) { return regions.get(r).clone(); }

    /**
     * The vertices of a region's PCA space, ascending (a copy): the region widened by
     * {@link RegionSupport#band} of surface, so neighbouring regions' supports overlap
     * ({@link RegionSupport}).
     */
    public int[] regionSupport(FaceRegion r) { return support(r).vertices(); }

    /**
     * A region's blend weights ({@link RegionSupport}), one per vertex of {@link #regionSupport}, in
     * its order (a copy): 1 on the region's own vertices, falling smoothly to 0 at the band's edge.
     */
    public double[] regionWeights(FaceRegion r) { return support(r).weights(); }

    /**
     * A region's blend weights for any vertex list (say, that of a region space read from a file
     * built with another support): each vertex's {@link RegionSupport} weight, 0 off the support.
     */
    public double[] regionWeights(FaceRegion r, int[] vertices) {
        RegionSupport s = support(r);
        int[] vs = s.vertices();
        double[] w = s.weights(), out = new double[vertices.length];
        for (int i = 0; i < vertices.length; i++) {
            int k = Arrays.binarySearch(vs, vertices[i]);
            out[i] = k >= 0 ? w[k] : 0;
        }
        return out;
    }

    private synchronized RegionSupport support(FaceRegion r) {
        if (topology == null) topology = MeshTopology.of(mesh);
        return supports.computeIfAbsent(r, k -> RegionSupport.of(topology, mesh.positions(), regions.get(k), RegionSupport.band(k)));
    }
}
