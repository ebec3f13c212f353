package libtrifocal.bench.boofcv;

import boofcv.factory.geo.ConfigTrifocal;
import boofcv.factory.geo.EnumTrifocal;

/** Which BoofCV trifocal estimator a run uses; both with BoofCV's default settings. */
enum Method {
    /** EnumTrifocal.LINEAR_7: TrifocalLinearPoint7. */
    LINEAR(EnumTrifocal.LINEAR_7),
    /** EnumTrifocal.ALGEBRAIC_7: TrifocalAlgebraicPoint7 (H&amp;Z Algorithm 16.2). */
    ALGEBRAIC(EnumTrifocal.ALGEBRAIC_7);

    final EnumTrifocal boof;

    Method(EnumTrifocal boof) {
        this.boof = boof;
    }

    /** BoofCV's ConfigTrifocal defaults, only the estimator chosen. */
    ConfigTrifocal config() {
        ConfigTrifocal c = new ConfigTrifocal();
        c.which = boof;
        return c;
    }

    String label() {
        return name().toLowerCase(java.util.Locale.ROOT);
    }

    static Method parse(String s) {
        switch (s) {
            case "linear":
                return LINEAR;
            case "algebraic":
                return ALGEBRAIC;
            default:
                throw new IllegalArgumentException("method must be 'linear' or 'algebraic', not '"
                        + s + "'");
        }
    }
}
