package libtrifocal.bench.boofcv;

import boofcv.BoofVersion;

import java.util.Arrays;
import java.util.List;

/**
 * BoofCV peer benchmark for libtrifocal (points only). See README.md.
 *
 * <pre>
 *   time linear|algebraic [--triangulation dlt|geometric] [--warmup N] [--warmup-seconds S]
 *        [--reps N] [--min-rep-ms MS] FILE...
 *   estimate linear|algebraic [--triangulation dlt|geometric] FILE...
 *   accuracy FILE...
 *   version
 * </pre>
 * Exit status: 0 done, 1 a file could not be read or solved, 2 bad usage.
 */
public final class Main {
    private Main() {
    }

    static final String USAGE = String.join("\n",
            "usage: bench-boofcv time linear|algebraic [--triangulation dlt|geometric]",
            "                          [--warmup N] [--warmup-seconds S] [--reps N]",
            "                          [--min-rep-ms MS] FILE...",
            "       bench-boofcv estimate linear|algebraic [--triangulation dlt|geometric] FILE...",
            "       bench-boofcv accuracy FILE...",
            "       bench-boofcv version");

    public static void main(String[] args) {
        System.exit(run(args));
    }

    static int run(String[] args) {
        if (args.length == 0)
            return usage("no command");
        List<String> rest = Arrays.asList(args).subList(1, args.length);
        try {
            switch (args[0]) {
                case "time":
                    return TimeCommand.run(rest);
                case "estimate":
                    return EstimateCommand.run(rest);
                case "accuracy":
                    return AccuracyCommand.run(rest);
                case "version":
                    System.out.println("BoofCV " + BoofVersion.VERSION + " (git " + BoofVersion.GIT_SHA
                            + "), Java " + Runtime.version() + " " + System.getProperty("java.vm.name"));
                    return 0;
                case "-h":
                case "--help":
                case "help":
                    System.out.println(USAGE);
                    return 0;
                default:
                    return usage("unknown command '" + args[0] + "'");
            }
        } catch (UsageException e) {
            return usage(e.getMessage());
        }
    }

    static int usage(String why) {
        System.err.println("bench-boofcv: " + why);
        System.err.println(USAGE);
        return 2;
    }

    static String versionTag() {
        return "BoofCV " + BoofVersion.VERSION;
    }

    /** Bad command-line arguments (exit status 2). */
    static final class UsageException extends RuntimeException {
        private static final long serialVersionUID = 1L;

        UsageException(String why) {
            super(why);
        }
    }

    static Method method(List<String> args) {
        if (args.isEmpty())
            throw new UsageException("missing method (linear or algebraic)");
        try {
            return Method.parse(args.get(0));
        } catch (IllegalArgumentException e) {
            throw new UsageException(e.getMessage());
        }
    }

    /** Reads FILE, refusing one with fewer than the 7 points BoofCV's estimators need. */
    static TripleFile load(String file) throws java.io.IOException {
        TripleFile f = TripleFile.read(file);
        if (f.points.size() < 7)
            throw new IllegalArgumentException(file + ": " + f.points.size()
                    + " point triples, BoofCV's estimators need at least 7");
        return f;
    }

    static void fail(String file, Exception e) {
        String msg = e.getMessage();
        if (e instanceof java.nio.file.NoSuchFileException)
            msg = "no such file";
        else if (e instanceof java.io.IOException)
            msg = "cannot read (" + e + ")";
        else if (msg == null || msg.isEmpty())
            msg = e.toString();
        if (!msg.startsWith(file + ":"))
            msg = file + ": " + msg;
        System.err.println("bench-boofcv: " + msg);
    }
}
