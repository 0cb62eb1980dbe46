package org.facefit.mesh;

import java.util.Objects;

/**
 * A surface material as read from an MTL file: a name, a diffuse colour and an optional diffuse
 * texture. {@code diffuseTexture} is the path as written in the MTL file (resolve it against the MTL
 * file's folder), or {@code null}.
 */
public record Material(String name, double[] diffuseColor, String diffuseTexture) {
    public Material {
        Objects.requireNonNull(name, "name");
        if (diffuseColor == null) diffuseColor = new double[] {0.8, 0.8, 0.8};
        if (diffuseColor.length != 3) throw new IllegalArgumentException("diffuse colour needs 3 components");
    }

    public static Material named(String name) {
        return new Material(name, null, null);
    }
}
