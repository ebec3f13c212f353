package libtrifocal.bench.boofcv;

import java.util.List;
import java.util.Locale;

/**
 * {@code time linear|algebraic [OPTIONS] FILE...}: per file, the time of one
 * {@link BoofPipeline#run} (tensor + cameras + triangulation of every point),
 * one RESULT line each:
 * <pre>
 * RESULT boofcv METHOD TRIANGULATION POINTS median_us p25_us p75_us min_us max_us cpu_median_us REPS CALLS FILE
 * </pre>
 */
final class TimeCommand {
    private TimeCommand() {
    }

    static int run(List<String> args) {
        Method m = Main.method(args);
        Options o = Options.parse(args.subList(1, args.size()), true);
        Timing timing = o.timing;
        System.out.printf(Locale.ROOT, "# %s, Java %s; %s, triangulation %s; warm-up >= %d calls and"
                        + " >= %.1f s, %d repetitions of >= %.0f ms each; times per call in microseconds%n",
                Main.versionTag(), Runtime.version(), m.boof, o.triangulation.boof, timing.warmupCalls,
                timing.warmupSeconds, timing.reps, timing.minRepMs);
        System.out.println("# RESULT boofcv method triangulation points median_us p25_us p75_us min_us"
                + " max_us cpu_median_us reps calls_per_rep file");
        int status = 0;
        for (String file : o.files) {
            try {
                TripleFile f = Main.load(file);
                BoofPipeline p = new BoofPipeline(m, o.triangulation);
                Timing.Summary s = timing.measure(p, f.points);
                System.out.printf(Locale.ROOT,
                        "RESULT boofcv %s %s %d %.3f %.3f %.3f %.3f %.3f %.3f %d %d %s%n",
                        m.label(), o.triangulation.label(), f.points.size(), s.medianUs, s.p25Us,
                        s.p75Us, s.minUs, s.maxUs, s.cpuMedianUs, s.reps, s.calls, file);
                System.out.flush();
            } catch (Exception e) {
                Main.fail(file, e);
                status = 1;
            }
        }
        return status;
    }
}
