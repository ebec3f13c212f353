package libtrifocal.bench.boofcv;

import boofcv.struct.geo.TrifocalTensor;
import org.ejml.data.DMatrixRMaj;

/**
 * BoofCV's TrifocalTensor in libtrifocal's convention.
 *
 * <p>BoofCV builds the tensor from P1 = [I|0], P2, P3 as
 * {@code T_i(j,k) = P2(j,i) P3(k,3) - P2(j,3) P3(k,i)} with T_i = {@code getT(i)}
 * (T1, T2, T3 for i = 0, 1, 2) a row-major 3x3 matrix indexed (j, k). That is
 * DESIGN.md's eq. (3) entry for entry, so the mapping is the identity on the
 * indices: {@code T[9*i + 3*j + k] = getT(i).get(j, k)}; only the scale and the
 * sign need fixing (unit Frobenius norm, largest-magnitude entry positive).
 * Checked against libtrifocal on noise-free scenes (check_clean.sh).</p>
 */
final class TensorConvention {
    private TensorConvention() {
    }

    static double[] toLibtrifocal(TrifocalTensor t) {
        double[] out = new double[27];
        for (int i = 0; i < 3; i++) {
            DMatrixRMaj Ti = t.getT(i);
            for (int j = 0; j < 3; j++)
                for (int k = 0; k < 3; k++)
                    out[9 * i + 3 * j + k] = Ti.get(j, k);
        }
        normalise(out);
        return out;
    }

    /** Unit Frobenius norm, entry of largest magnitude positive (first such on ties). */
    static void normalise(double[] v) {
        double ss = 0;
        int big = 0;
        for (int i = 0; i < v.length; i++) {
            ss += v[i] * v[i];
            if (Math.abs(v[i]) > Math.abs(v[big]))
                big = i;
        }
        double s = Math.sqrt(ss);
        if (s == 0)
            return;
        if (v[big] < 0)
            s = -s;
        for (int i = 0; i < v.length; i++)
            v[i] /= s;
    }
}
