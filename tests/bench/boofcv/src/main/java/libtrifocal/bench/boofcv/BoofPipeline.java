package libtrifocal.bench.boofcv;

import boofcv.abst.geo.Estimate1ofTrifocalTensor;
import boofcv.abst.geo.TriangulateNViewsProjective;
import boofcv.alg.geo.trifocal.TrifocalExtractGeometries;
import boofcv.factory.geo.FactoryMultiView;
import boofcv.struct.geo.AssociatedTriple;
import boofcv.struct.geo.TrifocalTensor;
import georegression.struct.point.Point2D_F64;
import georegression.struct.point.Point4D_F64;
import org.ejml.data.DMatrixRMaj;

import java.util.ArrayList;
import java.util.List;

/**
 * BoofCV's counterpart of libtrifocal's linear pipeline: tensor from point
 * triples, camera matrices from the tensor, triangulation of every point.
 *
 * <ul>
 * <li>tensor: {@code FactoryMultiView.trifocal_1(ConfigTrifocal)} with LINEAR_7 or
 *     ALGEBRAIC_7 and BoofCV's defaults otherwise;</li>
 * <li>cameras: {@code TrifocalExtractGeometries.setTensor} + {@code extractCamera},
 *     the work {@code MultiViewOps.trifocalToCameraMatrices} does, with the helper
 *     kept between calls instead of made anew each time; P1 = [I|0];</li>
 * <li>points: {@code FactoryMultiView.triangulateNViewProj(ConfigTriangulation)} over
 *     the three views, homogeneous results; by default BoofCV's default, type DLT
 *     (TriangulateProjectiveLinearDLT: per-point normalised linear DLT, SVD null
 *     vector), or GEOMETRIC (that DLT refined on the reprojection error), see
 *     {@link Triangulation}.</li>
 * </ul>
 * One instance is reused for every call on a file; it is not thread-safe.
 */
final class BoofPipeline {
    final Method method;
    final Triangulation triangulation;
    private final Estimate1ofTrifocalTensor estimator;
    private final TrifocalExtractGeometries geometry = new TrifocalExtractGeometries();
    private final TriangulateNViewsProjective triangulator;

    /** Results of the last {@link #run}. */
    final TrifocalTensor tensor = new TrifocalTensor();
    final DMatrixRMaj P1 = new DMatrixRMaj(3, 4);
    final DMatrixRMaj P2 = new DMatrixRMaj(3, 4);
    final DMatrixRMaj P3 = new DMatrixRMaj(3, 4);
    private final List<DMatrixRMaj> cameras = List.of(P1, P2, P3);
    private final List<Point2D_F64> views = new ArrayList<>(3);
    private Point4D_F64[] structure = new Point4D_F64[0];
    private int count;
    private int failed;

    BoofPipeline(Method method, Triangulation triangulation) {
        this.method = method;
        this.triangulation = triangulation;
        this.estimator = FactoryMultiView.trifocal_1(method.config());
        this.triangulator = FactoryMultiView.triangulateNViewProj(triangulation.config());
        for (int i = 0; i < 3; i++)
            P1.set(i, i, 1.0);
        for (int i = 0; i < 3; i++)
            views.add(null);
    }

    /**
     * One full solve. Returns false when the estimator reports failure; a point
     * whose triangulation fails is left NaN and counted in {@link #failedPoints}.
     */
    boolean run(List<AssociatedTriple> obs) {
        if (!estimator.process(obs, tensor))
            return false;
        geometry.setTensor(tensor);
        geometry.extractCamera(P2, P3);
        ensureStructure(obs.size());
        failed = 0;
        for (int n = 0; n < count; n++) {
            AssociatedTriple t = obs.get(n);
            views.set(0, t.p1);
            views.set(1, t.p2);
            views.set(2, t.p3);
            Point4D_F64 X = structure[n];
            if (!triangulator.triangulate(views, cameras, X)) {
                X.setTo(Double.NaN, Double.NaN, Double.NaN, Double.NaN);
                failed++;
            }
        }
        return true;
    }

    private void ensureStructure(int n) {
        if (structure.length < n) {
            Point4D_F64[] grown = new Point4D_F64[n];
            System.arraycopy(structure, 0, grown, 0, structure.length);
            for (int i = structure.length; i < n; i++)
                grown[i] = new Point4D_F64();
            structure = grown;
        }
        count = n;
    }

    /** Homogeneous 3D point n of the last run. */
    Point4D_F64 point(int n) {
        return structure[n];
    }

    int pointCount() {
        return count;
    }

    int failedPoints() {
        return failed;
    }
}
