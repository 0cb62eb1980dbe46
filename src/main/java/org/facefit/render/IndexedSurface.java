package org.facefit.render;

import static org.lwjgl.opengl.GL33C.*;

import java.nio.IntBuffer;
import org.facefit.mesh.Mesh;
import org.lwjgl.PointerBuffer;
import org.lwjgl.system.MemoryUtil;

/**
 * The plain surface drawn through shared vertices ({@link IndexedLayout}): its vertex streams, the index
 * buffer in the order of its {@link SurfaceClusters}, the interactive level of detail
 * ({@link InteractiveLod}, its own element buffer over the same vertex buffers) and the culled draw
 * that submits only the clusters that can show. Part of {@link SurfaceGeometry}; one drawing thread.
 */
final class IndexedSurface {
    /** Meshes above this many triangles get an interactive level of detail. */
    static final int LOD_MIN_TRIANGLES = 60_000;
    /** About this many triangles in the interactive level of detail. */
    static final int LOD_TRIANGLES = 30_000;

    private final VertexStreams streams;
    private final int lodVao;
    private final int lodElements;
    private IndexedLayout layout;
    private IndexedLayout uploadedLayout;
    /** Clusters of the uploaded layout for culling; its index order is the one uploaded. */
    private SurfaceClusters clusters;
    private SurfaceClusters lodClusters;
    private IndexedLayout lodLayout;
    private int indexCount;
    private IntBuffer rangeCounts;
    private PointerBuffer rangeOffsets;
    private int[] rangeFirst = new int[0];
    private int[] rangeCount = new int[0];
    private int drawnTriangles;

    IndexedSurface() {
        streams = VertexStreams.indexed();
        lodVao = glGenVertexArrays();
        glBindVertexArray(lodVao);
        GlUploads.share(streams.positions, 0, 3);
        GlUploads.share(streams.normals, 1, 3);
        GlUploads.share(streams.texCoords, 2, 2);
        lodElements = glGenBuffers();
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, lodElements);
    }

    int indexCount() { return indexCount; }

    void clearIndexCount() { indexCount = 0; }

    void forgetVersions() { streams.forgetVersions(); }

    int drawnTriangles() { return drawnTriangles; }

    /** Uploads what changed in {@code mesh} (read on this thread). */
    void sync(Mesh mesh, GlUploads up, double[] vertexNormalScratch) {
        try {
            IndexedLayout l = IndexedLayout.of(mesh, layout);
            boolean relayout = l != uploadedLayout;
            layout = l;
            float[] p = streams.syncPositions(mesh, l, relayout, up, vertexNormalScratch);
            if (p != null) {
                uploadLayout(l, p, up);
                clusters.refresh(p);
                if (lodClusters != null) lodClusters.refresh(p);
                if (relayout && indexCount / 3 > LOD_MIN_TRIANGLES) {
                    lod(); // built with the mesh, not in the first interactive frame
                    glBindVertexArray(0);
                }
            }
            streams.syncTexCoords(mesh, l, relayout, up);
        } catch (ArrayIndexOutOfBoundsException e) {
            // The mesh changed while this frame read it (a mapping session being built on the shown
            // mesh in the background writes its UVs and positions): lay out and upload again next frame.
            layout = null;
            streams.forgetVersions();
        }
    }

    /** Uploads an indexed frame handed over by the thread that owns the mesh. */
    void take(CornerFrames.Frame f, GlUploads up) {
        uploadLayout(f.layout, f.positions, up);
        clusters.refresh(f.positions);
        if (lodClusters != null) lodClusters.refresh(f.positions);
        streams.take(f, up);
    }

    /**
     * Sends the index buffer of a layout that is not the one uploaded, in the order of its clusters
     * (binned by the GL vertex {@code positions} of the layout).
     */
    private void uploadLayout(IndexedLayout l, float[] positions, GlUploads up) {
        // A drag's frames come with the drag worker's own layout object, equal to the one uploaded: keep
        // the clusters and the level of detail (rebuilding them cost the first drag frame ≈ 0.3 s at 51k).
        if (l == uploadedLayout || l.sameAs(uploadedLayout)) return;
        up.wroteSurface();
        clusters = new SurfaceClusters(l.indices, positions, l.vertexOf);
        lodClusters = null;
        lodLayout = null;
        GlUploads.elements(streams.vao, streams.extra, clusters.indices);
        glBindVertexArray(0);
        uploadedLayout = l;
        indexCount = l.indices.length;
    }

    /**
     * The coarse surface of the uploaded layout, built on first use from the positions drawn then (see
     * {@link InteractiveLod}) and uploaded into its own element buffer.
     */
    private SurfaceClusters lod() {
        if (lodClusters != null && lodLayout == uploadedLayout) return lodClusters;
        float[] p = clusters.positions();
        int[] coarse = InteractiveLod.decimate(uploadedLayout.indices, p, LOD_TRIANGLES, InteractiveLod.boundaryVertices(uploadedLayout));
        lodClusters = new SurfaceClusters(coarse, p, uploadedLayout.vertexOf);
        lodClusters.refresh(p);
        lodLayout = uploadedLayout;
        GlUploads.elements(lodVao, lodElements, lodClusters.indices);
        return lodClusters;
    }

    /**
     * Draws with the bound program: the clusters that can show ({@link SurfaceClusters#cull}) of the full
     * surface, or of the coarse one when {@code interactiveLod} and the mesh is dense enough; every
     * cluster without {@code culling}.
     */
    void draw(ViewMatrices m, boolean interactiveLod, boolean culling) {
        glBindVertexArray(streams.vao);
        SurfaceClusters clusters = this.clusters;
        if (interactiveLod && clusters != null && indexCount / 3 > LOD_MIN_TRIANGLES) {
            clusters = lod();
            glBindVertexArray(lodVao);
        }
        if (!culling || clusters == null) {
            glDrawElements(GL_TRIANGLES, clusters == null ? indexCount : clusters.indices.length, GL_UNSIGNED_INT, 0L);
            drawnTriangles = clusters == null ? indexCount / 3 : clusters.indices.length / 3;
            return;
        }
        int n = clusters.clusterCount();
        if (rangeFirst.length < n) {
            rangeFirst = new int[n];
            rangeCount = new int[n];
        }
        int ranges = clusters.cull(m.viewProj, (float) m.eye.x, (float) m.eye.y, (float) m.eye.z, rangeFirst, rangeCount);
        drawnTriangles = clusters.visibleTriangles();
        if (ranges == 0) return;
        if (ranges == 1) {
            glDrawElements(GL_TRIANGLES, 3 * rangeCount[0], GL_UNSIGNED_INT, 12L * rangeFirst[0]);
            return;
        }
        if (rangeCounts == null || rangeCounts.capacity() < ranges) {
            freeRanges();
            rangeCounts = MemoryUtil.memAllocInt(n);
            rangeOffsets = MemoryUtil.memAllocPointer(n);
        }
        IntBuffer counts = rangeCounts.limit(ranges);
        PointerBuffer offsets = rangeOffsets.limit(ranges);
        for (int k = 0; k < ranges; k++) {
            counts.put(k, 3 * rangeCount[k]);
            offsets.put(k, 12L * rangeFirst[k]);
        }
        glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_INT, offsets);
    }

    /** The native range lists of {@link #draw} (off the LWJGL stack: a big mesh has more ranges than it holds). */
    private void freeRanges() {
        if (rangeCounts != null) MemoryUtil.memFree(rangeCounts);
        if (rangeOffsets != null) MemoryUtil.memFree(rangeOffsets);
        rangeCounts = null;
        rangeOffsets = null;
    }

    void delete() {
        freeRanges();
        streams.delete();
        glDeleteVertexArrays(lodVao);
        glDeleteBuffers(lodElements);
        lodClusters = null;
        lodLayout = null;
        uploadedLayout = null;
        clusters = null;
        indexCount = 0;
    }
}
