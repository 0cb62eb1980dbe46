package org.facefit.mapping;

import java.nio.file.Path;
import org.facefit.data.EmbeddedData;
import org.facefit.imaging.Png;
import org.facefit.imaging.RgbImage;
import org.facefit.project.Project;
import org.facefit.quality.MappingQuality;

/** Developer tool: writes the UV overlay of the default project to /tmp/mapdbg. */
public final class DebugDump {
    public static void main(String[] a) throws Exception {
        MappingSession s = new MappingSession(Project.defaultProject(), EmbeddedData.genericHead(), 512, 512); if (a.length > 0) s.variant(MappingSession.Variant.DIRECT);
        s.solve();
        if (a.length > 1) { s.fitTemplates(); java.util.Map<String, double[]> tp = s.textureTemplateParameters();
            for (var e : tp.entrySet()) { System.out.println(e.getKey() + " fit " + java.util.Arrays.toString(s.fittedTemplateParameters(e.getKey())) + "\n  tex " + java.util.Arrays.toString(e.getValue())); s.setTemplateParameters(e.getKey(), e.getValue()); }
            s.endDrag(); }
        MappingQuality q = s.quality();
        RgbImage tex = Png.read(EmbeddedData.open(EmbeddedData.PHOTO_PNG), "portrait");
        Png.write(UvOverlay.draw(tex, s.mesh().triangles(), s.uvs(), q.triangleFlipped(), s.snapshot().featureTexturePx()), Path.of("/tmp/mapdbg/uv.png"));
        MappingSnapshot sn = s.snapshot();
        double[] f = sn.flatUV();
        RgbImage blank = new RgbImage(512, 512);
        Png.write(UvOverlay.draw(blank, org.facefit.param.MeshRegion.of(s.mesh(), sn.regionTriangles()).triangles(), f, null, null), Path.of("/tmp/mapdbg/flat.png"));
        org.facefit.param.MeshRegion reg = org.facefit.param.MeshRegion.of(s.mesh(), sn.regionTriangles());
        MappingQuality fq = s.faceQuality();
        Png.write(UvOverlay.draw(tex, reg.triangles(), s.uvs(), fq.triangleFlipped(), sn.featureTexturePx()), Path.of("/tmp/mapdbg/face.png"));
        for (MappingSnapshot.Contour c : sn.contours()) {
            int n = c.vertices().length; double a3 = 0, af = 0, at = 0;
            for (int k = 0; k < n; k++) { int j = (k + 1) % n; int v = c.vertices()[k], w = c.vertices()[j];
                a3 += c.points3d()[3*k]*c.points3d()[3*j+1]-c.points3d()[3*j]*c.points3d()[3*k+1];
                af += f[2*v]*f[2*w+1]-f[2*w]*f[2*v+1];
                at += c.texturePx()[2*k]*(-c.texturePx()[2*j+1])-c.texturePx()[2*j]*(-c.texturePx()[2*k+1]); }
            System.out.println(c.name() + " " + n + " area3d(xy) " + a3 + " flat " + af + " tex(v up) " + at);
        }
        int cnt = 0; boolean[] fl = fq.triangleFlipped(); for (boolean b : fl) if (b) cnt++;
        System.out.println("region tris " + reg.triangles().length / 3 + " loops " + reg.boundaryLoops().size() + " flipped " + cnt);
        { int[] rt = reg.triangles(); double[] P = s.mesh().positions(); double[] U = s.uvs(); int pos = 0, neg = 0, mism = 0;
          for (int t = 0; t < rt.length / 3; t++) { int i = rt[3*t], j = rt[3*t+1], k = rt[3*t+2];
            double ax = (P[3*j]-P[3*i])*(P[3*k+1]-P[3*i+1]) - (P[3*k]-P[3*i])*(P[3*j+1]-P[3*i+1]);
            double au = (U[2*j]-U[2*i])*(U[2*k+1]-U[2*i+1]) - (U[2*k]-U[2*i])*(U[2*j+1]-U[2*i+1]);
            double nz = ax; if (nz > 0) pos++; else neg++; if ((au > 0) != (fl[t] ? false : true) ) {}
            if (Math.signum(ax) != Math.signum(au)) mism++; }
          System.out.println("front-view xy area pos " + pos + " neg " + neg + " sign mismatch xy vs uv " + mism); }
        { double[] P = s.mesh().positions(); double[] xy = new double[2 * s.mesh().vertexCount()];
          for (int v = 0; v < xy.length / 2; v++) { xy[2*v] = 0.5 + P[3*v] * 0.5; xy[2*v+1] = 0.5 + (P[3*v+1] - 0.3) * 0.5; }
          double mx=1e9,Mx=-1e9,my=1e9,My=-1e9; for (int v : reg.vertices()) { mx=Math.min(mx,P[3*v]);Mx=Math.max(Mx,P[3*v]);my=Math.min(my,P[3*v+1]);My=Math.max(My,P[3*v+1]);}
          double sc = 0.95 / Math.max(Mx-mx, My-my);
          for (int v = 0; v < xy.length / 2; v++) { xy[2*v] = 0.025 + (P[3*v]-mx)*sc; xy[2*v+1] = 0.025 + (P[3*v+1]-my)*sc; }
          Png.write(UvOverlay.draw(new RgbImage(800, 800), reg.triangles(), xy, fl, null), Path.of("/tmp/mapdbg/front.png")); }
        for (int[] l : reg.boundaryLoops()) System.out.println(" loop " + l.length);
    }
}
