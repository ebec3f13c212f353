package libtrifocal.bench.boofcv;

import java.util.ArrayList;
import java.util.List;

/**
 * The options after a command's method: {@code --triangulation dlt|geometric}
 * for every command, the timing options for {@code time} only; every other
 * argument is a FILE.
 */
final class Options {
    Triangulation triangulation = Triangulation.DLT;
    final Timing timing = new Timing();
    final List<String> files = new ArrayList<>();

    static Options parse(List<String> args, boolean timingOptions) {
        Options o = new Options();
        for (int i = 0; i < args.size(); i++) {
            String a = args.get(i);
            if (a.equals("--triangulation")) {
                try {
                    o.triangulation = Triangulation.parse(value(args, ++i, a));
                } catch (IllegalArgumentException e) {
                    throw new Main.UsageException(e.getMessage());
                }
            } else if (timingOptions && a.equals("--warmup")) {
                o.timing.warmupCalls = positiveInt(a, value(args, ++i, a));
            } else if (timingOptions && a.equals("--warmup-seconds")) {
                o.timing.warmupSeconds = nonNegative(a, value(args, ++i, a));
            } else if (timingOptions && a.equals("--reps")) {
                o.timing.reps = positiveInt(a, value(args, ++i, a));
            } else if (timingOptions && a.equals("--min-rep-ms")) {
                o.timing.minRepMs = nonNegative(a, value(args, ++i, a));
            } else if (a.startsWith("--")) {
                throw new Main.UsageException("unknown option '" + a + "'");
            } else {
                o.files.add(a);
            }
        }
        if (o.files.isEmpty())
            throw new Main.UsageException("no FILE given");
        return o;
    }

    private static String value(List<String> args, int i, String opt) {
        if (i >= args.size())
            throw new Main.UsageException(opt + " needs a value");
        return args.get(i);
    }

    private static int positiveInt(String opt, String v) {
        try {
            int n = Integer.parseInt(v);
            if (n > 0)
                return n;
        } catch (NumberFormatException ignored) {
            // reported below
        }
        throw new Main.UsageException(opt + " needs a positive integer, not '" + v + "'");
    }

    private static double nonNegative(String opt, String v) {
        try {
            double d = Double.parseDouble(v);
            if (d >= 0 && Double.isFinite(d))
                return d;
        } catch (NumberFormatException ignored) {
            // reported below
        }
        throw new Main.UsageException(opt + " needs a number >= 0, not '" + v + "'");
    }
}
