package libtrifocal.bench.boofcv;

import java.util.List;

/**
 * {@code estimate linear|algebraic [--triangulation dlt|geometric] FILE...}: one
 * JSON object per file and line: the tensor in libtrifocal's convention (see
 * {@link TensorConvention}), the cameras as BoofCV returns them (P1 = [I|0];
 * P2, P3 in BoofCV's own projective gauge and scale, so not comparable entry by
 * entry with libtrifocal's), and {@code points_rms} after triangulation with
 * those cameras.
 */
final class EstimateCommand {
    private EstimateCommand() {
    }

    static int run(List<String> args) {
        Method m = Main.method(args);
        Options o = Options.parse(args.subList(1, args.size()), false);
        int status = 0;
        for (String file : o.files) {
            try {
                TripleFile f = Main.load(file);
                BoofPipeline p = new BoofPipeline(m, o.triangulation);
                if (!p.run(f.points))
                    throw new IllegalStateException(m.boof + " reported failure");
                Json j = new Json()
                        .put("file", file)
                        .put("library", Main.versionTag())
                        .put("method", m.label())
                        .put("estimator", m.boof.name())
                        .put("triangulation", o.triangulation.label())
                        .put("points", f.points.size())
                        .put("lines_ignored", f.linesIgnored)
                        .put("tensor", TensorConvention.toLibtrifocal(p.tensor))
                        .put("cameras", p.P1, p.P2, p.P3)
                        .put("triangulation_failures", p.failedPoints())
                        .put("points_rms", Reprojection.pointsRms(p, f.points));
                System.out.println(j);
                System.out.flush();
            } catch (Exception e) {
                Main.fail(file, e);
                status = 1;
            }
        }
        return status;
    }
}
