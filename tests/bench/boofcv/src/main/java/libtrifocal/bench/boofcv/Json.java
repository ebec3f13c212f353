package libtrifocal.bench.boofcv;

import org.ejml.data.DMatrixRMaj;

/** A minimal JSON object writer for one output line (numbers round-trip; NaN is null). */
final class Json {
    private final StringBuilder sb = new StringBuilder("{");
    private boolean first = true;

    private StringBuilder key(String k) {
        if (!first)
            sb.append(", ");
        first = false;
        return string(sb, k).append(": ");
    }

    Json put(String k, String v) {
        string(key(k), v);
        return this;
    }

    Json put(String k, long v) {
        key(k).append(v);
        return this;
    }

    Json put(String k, double v) {
        number(key(k), v);
        return this;
    }

    Json put(String k, double[] v) {
        array(key(k), v);
        return this;
    }

    /** An array of 3x4 matrices, each as 12 row-major numbers. */
    Json put(String k, DMatrixRMaj... ms) {
        StringBuilder b = key(k).append('[');
        for (int i = 0; i < ms.length; i++) {
            if (i > 0)
                b.append(", ");
            array(b, ms[i].data, ms[i].getNumElements());
        }
        b.append(']');
        return this;
    }

    @Override
    public String toString() {
        return sb.toString() + "}";
    }

    private static void array(StringBuilder b, double[] v) {
        array(b, v, v.length);
    }

    private static void array(StringBuilder b, double[] v, int n) {
        b.append('[');
        for (int i = 0; i < n; i++) {
            if (i > 0)
                b.append(", ");
            number(b, v[i]);
        }
        b.append(']');
    }

    private static void number(StringBuilder b, double v) {
        if (Double.isFinite(v))
            b.append(v);
        else
            b.append("null");
    }

    private static StringBuilder string(StringBuilder b, String s) {
        b.append('"');
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c == '"' || c == '\\')
                b.append('\\').append(c);
            else if (c < 0x20)
                b.append(String.format("\\u%04x", (int) c));
            else
                b.append(c);
        }
        return b.append('"');
    }
}
