package libtrifocal.bench.boofcv;

import boofcv.struct.geo.AssociatedTriple;
import georegression.struct.point.Point2D_F64;
import georegression.struct.point.Point4D_F64;
import org.ejml.data.DMatrixRMaj;

import java.util.List;

/**
 * Point reprojection error the way libtrifocal reports {@code points_rms}: RMS over
 * (point, view) of the 2D distance in pixels between the measured and the
 * reprojected point. Points whose triangulation failed (NaN) are left out.
 */
final class Reprojection {
    private Reprojection() {
    }

    static double pointsRms(BoofPipeline p, List<AssociatedTriple> obs) {
        DMatrixRMaj[] P = {p.P1, p.P2, p.P3};
        double sum = 0;
        int terms = 0;
        for (int n = 0; n < p.pointCount(); n++) {
            Point4D_F64 X = p.point(n);
            if (Double.isNaN(X.x))
                continue;
            AssociatedTriple t = obs.get(n);
            for (int v = 0; v < 3; v++) {
                sum += squaredDistance(P[v], X, t.get(v));
                terms++;
            }
        }
        return terms == 0 ? Double.NaN : Math.sqrt(sum / terms);
    }

    private static double squaredDistance(DMatrixRMaj P, Point4D_F64 X, Point2D_F64 m) {
        double[] d = P.data;
        double u = d[0] * X.x + d[1] * X.y + d[2] * X.z + d[3] * X.w;
        double v = d[4] * X.x + d[5] * X.y + d[6] * X.z + d[7] * X.w;
        double w = d[8] * X.x + d[9] * X.y + d[10] * X.z + d[11] * X.w;
        double dx = u / w - m.x;
        double dy = v / w - m.y;
        return dx * dx + dy * dy;
    }
}
