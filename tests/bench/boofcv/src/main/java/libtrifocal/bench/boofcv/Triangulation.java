package libtrifocal.bench.boofcv;

import boofcv.factory.geo.ConfigTriangulation;

import java.util.Locale;

/**
 * Which of BoofCV's N-view projective triangulations a run uses
 * ({@code FactoryMultiView.triangulateNViewProj}).
 */
enum Triangulation {
    /**
     * BoofCV's default ({@code new ConfigTriangulation()}, type DLT):
     * TriangulateProjectiveLinearDLT, the linear estimate alone.
     */
    DLT(ConfigTriangulation.Type.DLT),
    /**
     * Type GEOMETRIC: the DLT estimate refined by TriangulateRefineProjectiveLS
     * (Levenberg-Marquardt on the point's pixel reprojection error, BoofCV's
     * default convergence settings) - what libtrifocal's triangulation does.
     */
    GEOMETRIC(ConfigTriangulation.Type.GEOMETRIC);

    final ConfigTriangulation.Type boof;

    Triangulation(ConfigTriangulation.Type boof) {
        this.boof = boof;
    }

    ConfigTriangulation config() {
        return new ConfigTriangulation(boof);
    }

    String label() {
        return name().toLowerCase(Locale.ROOT);
    }

    static Triangulation parse(String s) {
        for (Triangulation t : values())
            if (t.label().equals(s))
                return t;
        throw new IllegalArgumentException("triangulation must be 'dlt' or 'geometric', not '" + s + "'");
    }
}
