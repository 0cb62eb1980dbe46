package org.facefit.render;

/** The GLSL 330 core sources of {@link SceneRenderer}. */
final class Shaders {
    static final String SURFACE_VS = """
            #version 330 core
            layout(location = 0) in vec3 aPos;
            layout(location = 1) in vec3 aNormal;
            layout(location = 2) in vec2 aUv;
            uniform mat4 uView;
            uniform mat4 uProj;
            out vec3 vNormal;
            out vec3 vViewPos;
            out vec2 vUv;
            #ifndef PLAIN
            layout(location = 3) in vec2 aScalar;
            out vec3 vBary;
            flat out vec2 vScalar;
            #endif
            void main() {
                vec4 p = uView * vec4(aPos, 1.0);
                vViewPos = p.xyz;
                vNormal = mat3(uView) * aNormal;   // the view matrix is rigid
                vUv = aUv;
            #ifndef PLAIN
                int c = gl_VertexID % 3;            // one GL vertex per triangle corner
                vBary = vec3(c == 0, c == 1, c == 2);
                vScalar = aScalar;
            #endif
                gl_Position = uProj * p;
            }
            """;

    static final String SURFACE_FS = """
            #version 330 core
            in vec3 vNormal;
            in vec3 vViewPos;
            in vec2 vUv;
            #ifndef PLAIN
            in vec3 vBary;
            flat in vec2 vScalar;
            #endif
            uniform int uMode;            // 0 shaded, 1 textured, 2 wireframe only
            uniform bool uHasTexture;
            uniform sampler2D uTexture;
            uniform bool uWireOverlay;
            uniform vec3 uWireColor;
            uniform float uWireWidth;
            uniform bool uHasScalars;
            uniform sampler2D uColorMap;
            uniform vec2 uScalarRange;
            uniform vec3 uBaseColor;
            uniform vec3 uKeyDir;          // view space, unit, towards the light
            uniform vec3 uFillDir;
            out vec4 fragColor;

            #ifndef PLAIN
            float edge() {
                vec3 d = fwidth(vBary);
                vec3 a = smoothstep(vec3(0.0), d * uWireWidth, vBary);
                return 1.0 - min(min(a.x, a.y), a.z);
            }
            #endif

            void main() {
            #ifndef PLAIN
                float e = edge();
                if (uMode == 2) {
                    if (e < 0.5) discard;
                    fragColor = vec4(uWireColor, 1.0);
                    return;
                }
            #endif
                vec3 n = normalize(vNormal);
                if (!gl_FrontFacing) n = -n;       // inside of the head through the neck and eyes
                vec3 v = normalize(-vViewPos);
                vec3 albedo = uBaseColor;
                float specular = 0.25;
                if (uMode == 1 && uHasTexture) {
                    albedo = texture(uTexture, vec2(vUv.x, 1.0 - vUv.y)).rgb;   // OBJ v is up, images are top-down
                    specular = 0.08;
                }
            #ifndef PLAIN
                if (uHasScalars && vScalar.y > 0.5) {
                    float t = clamp((vScalar.x - uScalarRange.x) / max(uScalarRange.y - uScalarRange.x, 1e-20), 0.0, 1.0);
                    albedo = texture(uColorMap, vec2((t * 255.0 + 0.5) / 256.0, 0.5)).rgb;
                }
            #endif
                // Lambert for a key and a fill light, Blinn-Phong highlight from the key.
                float key = max(dot(n, uKeyDir), 0.0);
                float fill = max(dot(n, uFillDir), 0.0);
                vec3 h = normalize(uKeyDir + v);
                float spec = key > 0.0 ? pow(max(dot(n, h), 0.0), 40.0) : 0.0;
                vec3 col = albedo * (0.22 + 0.72 * key + 0.28 * fill) + vec3(specular * spec);
            #ifndef PLAIN
                if (uWireOverlay) col = mix(col, uWireColor, e);
            #endif
                fragColor = vec4(min(col, vec3(1.0)), 1.0);
            }
            """;

    static final String BACKGROUND_VS = """
            #version 330 core
            out float vT;
            void main() {
                // One triangle covering the viewport, from gl_VertexID alone.
                vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2) * 2.0 - 1.0;
                vT = p.y * 0.5 + 0.5;
                gl_Position = vec4(p, 1.0, 1.0);
            }
            """;

    static final String BACKGROUND_FS = """
            #version 330 core
            in float vT;
            uniform vec3 uTop;
            uniform vec3 uBottom;
            out vec4 fragColor;
            void main() {
                fragColor = vec4(mix(uBottom, uTop, clamp(vT, 0.0, 1.0)), 1.0);
            }
            """;

    static final String OVERLAY_VS = """
            #version 330 core
            layout(location = 0) in vec3 aPos;
            layout(location = 1) in vec3 aColor;
            uniform mat4 uViewProj;
            uniform float uPointSize;
            uniform float uDepthBias;
            out vec3 vColor;
            void main() {
                vColor = aColor;
                gl_Position = uViewProj * vec4(aPos, 1.0);
                gl_Position.z -= uDepthBias * gl_Position.w;   // towards the eye, to win over the surface it lies on
                gl_PointSize = uPointSize;
            }
            """;

    static final String POINT_FS = """
            #version 330 core
            in vec3 vColor;
            out vec4 fragColor;
            void main() {
                vec2 c = gl_PointCoord * 2.0 - 1.0;
                float r2 = dot(c, c);
                if (r2 > 1.0) discard;
                // A dark rim keeps light markers visible on light skin.
                fragColor = vec4(r2 > 0.55 ? vColor * 0.25 : vColor, 1.0);
            }
            """;

    /** Expands each line segment into a screen-space quad {@code uWidth} pixels wide (core profiles lack wide lines). */
    static final String LINE_GS = """
            #version 330 core
            layout(lines) in;
            layout(triangle_strip, max_vertices = 4) out;
            in vec3 vColor[];
            out vec3 gColor;
            uniform vec2 uViewport;
            uniform float uWidth;
            void main() {
                vec4 p0 = gl_in[0].gl_Position;
                vec4 p1 = gl_in[1].gl_Position;
                if (p0.w <= 0.0 || p1.w <= 0.0) return;   // behind the eye
                vec2 s0 = p0.xy / p0.w * uViewport;
                vec2 s1 = p1.xy / p1.w * uViewport;
                vec2 d = s1 - s0;
                float len = length(d);
                vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
                vec2 off = vec2(-dir.y, dir.x) * uWidth / uViewport;   // half width in NDC is uWidth/2 pixels * 2/viewport
                vec2 ext = dir * uWidth / uViewport;                  // square caps close small gaps at joints
                gColor = vColor[0];
                gl_Position = vec4(p0.xy + (-ext + off) * p0.w, p0.zw); EmitVertex();
                gl_Position = vec4(p0.xy + (-ext - off) * p0.w, p0.zw); EmitVertex();
                gColor = vColor[1];
                gl_Position = vec4(p1.xy + (ext + off) * p1.w, p1.zw); EmitVertex();
                gl_Position = vec4(p1.xy + (ext - off) * p1.w, p1.zw); EmitVertex();
                EndPrimitive();
            }
            """;

    static final String LINE_FS = """
            #version 330 core
            in vec3 gColor;
            out vec4 fragColor;
            void main() {
                fragColor = vec4(gColor, 1.0);
            }
            """;

    /** Digit sprites of point labels: each GL point is one digit, offset in pixels from its marker. */
    static final String LABEL_VS = """
            #version 330 core
            layout(location = 0) in vec3 aPos;
            layout(location = 1) in vec3 aGlyph;   // digit, x and y offset in pixels (y up)
            uniform mat4 uViewProj;
            uniform vec2 uViewport;
            uniform float uSpriteSize;
            uniform float uDepthBias;
            flat out int vDigit;
            void main() {
                vDigit = int(aGlyph.x + 0.5);
                vec4 p = uViewProj * vec4(aPos, 1.0);
                p.xy += aGlyph.yz * 2.0 / uViewport * p.w;
                p.z -= uDepthBias * p.w;
                gl_Position = p;
                gl_PointSize = uSpriteSize;
            }
            """;

    /** A 3×5 bitmap font in a 4×6 cell (one column and row of spacing); bit 14 is the top left. */
    static final String LABEL_FS = """
            #version 330 core
            flat in int vDigit;
            uniform int uGlyphs[10];
            uniform vec3 uTextColor;
            uniform vec3 uBoxColor;
            out vec4 fragColor;
            void main() {
                ivec2 cell = ivec2(floor(gl_PointCoord * 6.0));   // gl_PointCoord: origin top left
                if (cell.x > 3) discard;                           // the advance is 4 cells
                bool on = cell.x < 3 && cell.y < 5 && ((uGlyphs[vDigit] >> (14 - (cell.y * 3 + cell.x))) & 1) == 1;
                fragColor = vec4(on ? uTextColor : uBoxColor, 1.0);
            }
            """;

    private Shaders() {
    }

    /**
     * {@code source} with {@code #define PLAIN} after its version line: the surface shaders without the
     * wireframe (barycentrics, {@code discard}) and per-triangle colours. A fragment shader without
     * {@code discard} lets llvmpipe test depth before shading (early depth test), so hidden fragments
     * cost almost nothing; the plain surface is the same arithmetic and the same picture.
     */
    static String plain(String source) {
        int eol = source.indexOf('\n');
        return source.substring(0, eol + 1) + "#define PLAIN\n" + source.substring(eol + 1);
    }
}
