package org.facefit.data;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.ObjReader;

/**
 * The data FaceFit carries in its jar: the generic head (MakeHuman hm08, CC0) and the default
 * portrait (NASA, public domain). See the PROVENANCE.md files beside them in the resources.
 */
public final class EmbeddedData {
    public static final String HEAD_OBJ = "/org/facefit/data/head/hm08_head_only.obj";
    public static final String HEAD_LANDMARKS_HEURISTIC = "/org/facefit/data/head/hm08_head_landmarks_heuristic.json";
    public static final String PHOTO_PNG = "/org/facefit/data/photo/astronaut_eileen_collins_nasa_pd.png";
    public static final String PHOTO_LANDMARKS = "/org/facefit/data/photo/astronaut_eileen_collins_nasa_pd.mediapipe478.json";
    public static final String MEDIAPIPE_REGIONS = "/org/facefit/data/photo/mediapipe468_annotations_and_ibug68_map.json";

    private EmbeddedData() {
    }

    /** Opens a bundled resource; the caller closes it. */
    public static InputStream open(String resource) {
        InputStream in = EmbeddedData.class.getResourceAsStream(resource);
        if (in == null) throw new IllegalStateException("bundled resource missing from the jar: " + resource);
        return in;
    }

    /** A fresh copy of the generic head (3,260 vertices; quads triangulated; with its UVs). */
    public static Mesh genericHead() {
        try (InputStream in = open(HEAD_OBJ)) {
            return ObjReader.read(in, "embedded generic head");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
