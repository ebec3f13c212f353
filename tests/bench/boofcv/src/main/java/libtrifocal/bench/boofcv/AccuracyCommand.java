package libtrifocal.bench.boofcv;

import java.util.List;
import java.util.Locale;

/**
 * {@code accuracy FILE...}: per file one tab-separated line of point
 * reprojection RMS values (pixels, as libtrifocal's {@code points_rms}):
 * <pre>
 * FILE POINTS ALGEBRAIC_RMS ALGEBRAIC_GEOMETRIC_RMS LINEAR_RMS LINEAR_GEOMETRIC_RMS
 * </pre>
 * ALGEBRAIC_7 / LINEAR_7, each with BoofCV's default (DLT) triangulation and
 * with the GEOMETRIC one (DLT + reprojection-error refinement, which is what
 * libtrifocal's triangulation does). A file that fails gives NaN in its columns
 * and exit status 1.
 */
final class AccuracyCommand {
    private AccuracyCommand() {
    }

    private static final Method[] METHODS = {Method.ALGEBRAIC, Method.LINEAR};

    static int run(List<String> args) {
        Options o = Options.parse(args, false);
        System.out.println("# file\tpoints\talgebraic_rms\talgebraic_geometric_rms\tlinear_rms"
                + "\tlinear_geometric_rms\t(" + Main.versionTag() + ", pixels)");
        BoofPipeline[] pipes = new BoofPipeline[2 * METHODS.length];
        for (int i = 0; i < METHODS.length; i++) {
            pipes[2 * i] = new BoofPipeline(METHODS[i], Triangulation.DLT);
            pipes[2 * i + 1] = new BoofPipeline(METHODS[i], Triangulation.GEOMETRIC);
        }
        int status = 0;
        for (String file : o.files) {
            int n = 0;
            double[] rms = new double[pipes.length];
            java.util.Arrays.fill(rms, Double.NaN);
            try {
                TripleFile f = Main.load(file);
                n = f.points.size();
                for (int i = 0; i < pipes.length; i++)
                    rms[i] = rms(pipes[i], f);
            } catch (Exception e) {
                Main.fail(file, e);
                status = 1;
            }
            StringBuilder line = new StringBuilder(file).append('\t').append(n);
            for (double r : rms)
                line.append('\t').append(String.format(Locale.ROOT, "%.17g", r));
            System.out.println(line);
            System.out.flush();
        }
        return status;
    }

    private static double rms(BoofPipeline p, TripleFile f) {
        if (!p.run(f.points))
            throw new IllegalStateException(p.method.boof + " reported failure");
        return Reprojection.pointsRms(p, f.points);
    }
}
