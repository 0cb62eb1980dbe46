package org.facefit.render;

import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;

public class ClusterDebugMain {
    public static void main(String[] args) {
        Mesh m = EmbeddedData.genericHead();
        if (args.length > 0) m = Subdivision.loop(m, Integer.parseInt(args[0]));
        IndexedLayout l = IndexedLayout.of(m, null);
        float[] p = l.positions(m, null);
        SurfaceClusters c = new SurfaceClusters(l.indices, p, l.vertexOf);
        c.refresh(p);
        System.out.println("CLUSTERS " + c.clusterCount() + " loops " + c.loopCount() + " bounds " + Bounds.of(m));
        int[][] loops = BoundaryLoops.of(l.indices, l.vertexOf, l.vertexCount());
        for (int[] lp : loops) {
            double lx=1e9,hx=-1e9,ly=1e9,hy=-1e9,lz=1e9,hz=-1e9;
            for (int v : lp) { lx=Math.min(lx,p[3*v]);hx=Math.max(hx,p[3*v]);ly=Math.min(ly,p[3*v+1]);hy=Math.max(hy,p[3*v+1]);lz=Math.min(lz,p[3*v+2]);hz=Math.max(hz,p[3*v+2]);}
            System.out.printf("loop %d verts x %.2f..%.2f y %.2f..%.2f z %.2f..%.2f%n", lp.length, lx,hx,ly,hy,lz,hz);
        }
        int cone = 0; double rs = 0;
        for (int k = 0; k < c.clusterCount(); k++) { if (c.cones[4*k+3] > 0) cone++; rs += c.spheres[4*k+3]; }
        System.out.printf("cones usable %d of %d, mean radius %.3f%n", cone, c.clusterCount(), rs / c.clusterCount());
        Camera cam = new Camera().preset(Camera.Preset.FRONT).fit(Bounds.of(m)).zoom(0.8);
        org.joml.Vector3d e = cam.eye(new org.joml.Vector3d());
        int back = 0;
        for (int k = 0; k < c.clusterCount(); k++) if (c.backFacing(k, (float) e.x, (float) e.y, (float) e.z)) back++;
        System.out.println("eye " + e + " back-facing clusters " + back);
        int bt = 0, exact = 0;
        for (int k = 0; k < c.clusterCount(); k++) if (c.backFacing(k, (float) e.x, (float) e.y, (float) e.z)) bt += c.first[k+1]-c.first[k];
        for (int t = 0; t < l.indices.length/3; t++) {
            int a=3*l.indices[3*t], b=3*l.indices[3*t+1], d=3*l.indices[3*t+2];
            double ux=p[b]-p[a],uy=p[b+1]-p[a+1],uz=p[b+2]-p[a+2],vx=p[d]-p[a],vy=p[d+1]-p[a+1],vz=p[d+2]-p[a+2];
            double nx=uy*vz-uz*vy,ny=uz*vx-ux*vz,nz=ux*vy-uy*vx;
            if (nx*(e.x-p[a])+ny*(e.y-p[a+1])+nz*(e.z-p[a+2]) < 0) exact++;
        }
        System.out.println("back-facing triangles by cluster " + bt + ", exactly " + exact + " of " + l.indices.length/3);
        org.joml.Matrix4f v = cam.viewMatrix(new org.joml.Matrix4f()), pr = cam.projectionMatrix(700, 653, new org.joml.Matrix4f());
        org.joml.Matrix4f vp = pr.mul(v, new org.joml.Matrix4f());
        int[] rf = new int[c.clusterCount()], rc = new int[c.clusterCount()];
        int ranges = c.cull(vp, (float) e.x, (float) e.y, (float) e.z, rf, rc);
        System.out.println("cull: ranges " + ranges + " visible triangles " + c.visibleTriangles());
    }
}
