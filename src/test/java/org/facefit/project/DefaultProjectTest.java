package org.facefit.project;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.DataInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.List;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.HeadLandmarks;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.Test;

/** The embedded default project loads and is consistent with the head and the portrait. */
class DefaultProjectTest {
    /** A contour polygon smaller than this (mesh: dm², texture: px²) would be degenerate. */
    static final double MIN_MESH_AREA = 1e-4;
    static final double MIN_TEXTURE_AREA = 10;

    static final Mesh HEAD = EmbeddedData.genericHead();
    static final Project P = Project.defaultProject();

    @Test
    void loadsWithEmbeddedSourcesAndExistingVertices() {
        assertEquals(Project.EMBEDDED_HEAD, P.meshSource());
        assertEquals(Project.EMBEDDED_PORTRAIT, P.textureSource());
        assertTrue(P.problems().isEmpty(), P.problems().toString());
        for (Correspondence c : P.correspondences().all()) {
            assertTrue(c.mesh().isValidFor(HEAD), "correspondence " + c.id() + " refers to an existing vertex");
        }
    }

    @Test
    void hasClosedMouthEyeAndBorderContoursOfSensibleSize() {
        int[][] sizes = {{8, 12}, {8, 12}, {12, 16}, {14, 24}, {20, 30}};
        FeatureContour.Name[] names = {FeatureContour.Name.LEFT_EYE, FeatureContour.Name.RIGHT_EYE, FeatureContour.Name.MOUTH_INNER,
            FeatureContour.Name.MOUTH_OUTER, FeatureContour.Name.FACE_BORDER};
        for (int i = 0; i < names.length; i++) {
            FeatureContour c = P.contour(names[i]).orElseThrow();
            assertTrue(c.closed(), names[i] + " is closed");
            assertTrue(c.size() >= sizes[i][0] && c.size() <= sizes[i][1], names[i] + " has " + c.size() + " points");
        }
    }

    @Test
    void texturePointsAreInsideThePortrait() throws IOException {
        int[] size = pngSize();
        assertEquals(512, size[0]);
        assertEquals(512, size[1]);
        for (Correspondence c : P.correspondences().all()) {
            assertTrue(c.texture().isInside(size[0], size[1]), "correspondence " + c.id() + " at " + c.texture());
        }
    }

    @Test
    void eachContourTurnsTheSameWayOnMeshAndTexture() {
        for (FeatureContour c : P.contours()) {
            List<Correspondence> cs = c.resolve(P.correspondences());
            double meshArea = 0, texArea = 0;
            for (int i = 0; i < cs.size(); i++) {
                int a = cs.get(i).mesh().vertex(), b = cs.get((i + 1) % cs.size()).mesh().vertex();
                meshArea += 0.5 * (HEAD.x(a) * HEAD.y(b) - HEAD.x(b) * HEAD.y(a));
                // texture y points down: flip it to compare with the mesh's y up
                double ax = cs.get(i).texture().x(), ay = -cs.get(i).texture().y();
                double bx = cs.get((i + 1) % cs.size()).texture().x(), by = -cs.get((i + 1) % cs.size()).texture().y();
                texArea += 0.5 * (ax * by - bx * ay);
            }
            assertTrue(Math.abs(meshArea) > MIN_MESH_AREA, c.name() + " mesh polygon is not degenerate: " + meshArea);
            assertTrue(Math.abs(texArea) > MIN_TEXTURE_AREA, c.name() + " texture polygon is not degenerate: " + texArea);
            assertEquals(Math.signum(meshArea), Math.signum(texArea), c.name() + " winds the same way on mesh and texture");
        }
    }

    @Test
    void meshFeaturePointsFollowTheirContourLoopInOrder() {
        HeadLandmarks lm = HeadLandmarks.embedded();
        for (FeatureContour c : P.contours()) {
            int[] loop = lm.contour(c.name()).orElseThrow();
            List<Integer> pos = new ArrayList<>();
            for (Correspondence k : c.resolve(P.correspondences())) {
                int at = -1;
                for (int i = 0; i < loop.length; i++) if (loop[i] == k.mesh().vertex()) at = i;
                assertTrue(at >= 0, c.name() + ": vertex " + k.mesh().vertex() + " lies on the head's " + c.name() + " loop");
                pos.add(at);
            }
            int descents = 0;
            for (int i = 0; i < pos.size(); i++) if (pos.get((i + 1) % pos.size()) < pos.get(i)) descents++;
            assertEquals(1, descents, c.name() + ": the points go once round the loop in its direction " + pos);
        }
    }

    @Test
    void leftAndRightMatchOnMeshAndPhoto() throws IOException {
        // character's left = +x on the head = the image's right in a frontal photo
        double leftTex = meanTextureX(FeatureContour.Name.LEFT_EYE), rightTex = meanTextureX(FeatureContour.Name.RIGHT_EYE);
        assertTrue(leftTex > rightTex, "the left eye is on the image's right");
        for (Correspondence c : P.contour(FeatureContour.Name.LEFT_EYE).orElseThrow().resolve(P.correspondences())) {
            assertTrue(HEAD.x(c.mesh().vertex()) > 0, "left eye on the head's +x side");
        }
        // each texture eye contour encloses one MediaPipe iris centre (468, 473), not the same one
        double[][] mp = mediapipe();
        int l = irisInside(FeatureContour.Name.LEFT_EYE, mp), r = irisInside(FeatureContour.Name.RIGHT_EYE, mp);
        assertTrue(l >= 0 && r >= 0 && l != r, "each eye contour holds its own iris: " + l + ", " + r);
    }

    @Test
    void faceBorderTextureEnclosesEyesAndMouth() {
        List<double[]> border = texturePolygon(FeatureContour.Name.FACE_BORDER);
        for (FeatureContour.Name n : new FeatureContour.Name[] {FeatureContour.Name.LEFT_EYE, FeatureContour.Name.RIGHT_EYE, FeatureContour.Name.MOUTH_INNER}) {
            for (double[] q : texturePolygon(n)) assertTrue(inside(border, q[0], q[1]), n + " texture point inside the face border");
        }
    }

    private static int irisInside(FeatureContour.Name eye, double[][] mp) {
        List<double[]> poly = texturePolygon(eye);
        for (int i : new int[] {468, 473}) if (inside(poly, mp[i][0], mp[i][1])) return i;
        return -1;
    }

    private static List<double[]> texturePolygon(FeatureContour.Name n) {
        return P.contour(n).orElseThrow().resolve(P.correspondences()).stream().map(c -> new double[] {c.texture().x(), c.texture().y()}).toList();
    }

    private static double meanTextureX(FeatureContour.Name n) {
        return texturePolygon(n).stream().mapToDouble(q -> q[0]).average().orElseThrow();
    }

    /** Even-odd point in polygon. */
    static boolean inside(List<double[]> poly, double x, double y) {
        boolean in = false;
        for (int i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
            double[] a = poly.get(i), b = poly.get(j);
            if ((a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
        }
        return in;
    }

    private static double[][] mediapipe() throws IOException {
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_LANDMARKS)) {
            JsonNode a = new ObjectMapper().readTree(in).get("landmarks_xyz");
            double[][] out = new double[a.size()][];
            for (int i = 0; i < a.size(); i++) out[i] = new double[] {a.get(i).get(0).doubleValue(), a.get(i).get(1).doubleValue()};
            return out;
        }
    }

    /** Width and height from the PNG's IHDR chunk (no AWT in the core test group). */
    private static int[] pngSize() throws IOException {
        try (DataInputStream in = new DataInputStream(EmbeddedData.open(EmbeddedData.PHOTO_PNG))) {
            in.skipNBytes(16);
            return new int[] {in.readInt(), in.readInt()};
        }
    }
}
