package org.facefit.render;

import org.facefit.mesh.Mesh;

/**
 * How a mesh becomes GL vertices for the surface: one per triangle corner ({@link #CORNERS}, from
 * {@link CornerArrays}) or shared where position, UV and normal agree ({@link IndexedLayout}). Each
 * method fills {@code dest} when it has the right length, else a new array, and returns it.
 */
interface VertexLayout {
    /** One GL vertex per triangle corner (#F·3). */
    VertexLayout CORNERS = new VertexLayout() {
        @Override
        public float[] positions(Mesh mesh, float[] dest) {
            return CornerArrays.positions(mesh, dest);
        }

        @Override
        public float[] normals(Mesh mesh, float[] dest, double[] vertexScratch) {
            return CornerArrays.normals(mesh, dest, vertexScratch);
        }

        @Override
        public float[] texCoords(Mesh mesh, float[] dest) {
            return CornerArrays.texCoords(mesh, dest);
        }
    };

    /** GL vertices × 3 positions. */
    float[] positions(Mesh mesh, float[] dest);

    /** GL vertices × 3 unit normals; {@code vertexScratch} holds #V × 3 smooth vertex normals on the way. */
    float[] normals(Mesh mesh, float[] dest, double[] vertexScratch);

    /** GL vertices × 2 UVs (zeros without UVs). */
    float[] texCoords(Mesh mesh, float[] dest);
}
