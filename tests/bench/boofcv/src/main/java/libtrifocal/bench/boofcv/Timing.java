package libtrifocal.bench.boofcv;

import boofcv.struct.geo.AssociatedTriple;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Arrays;
import java.util.List;

/**
 * Times {@link BoofPipeline#run} on one file in a warmed JVM.
 *
 * <p>Warm-up: at least {@code warmupCalls} calls and {@code warmupSeconds} of
 * running, so the JIT has compiled the hot paths. Then the number of calls per
 * repetition is chosen so that one repetition lasts at least {@code minRepMs}
 * (of thread CPU time where the JVM measures it, so of wall time too),
 * and {@code reps} repetitions are timed (System.nanoTime; thread CPU time too,
 * since the machine may be shared). A repetition's time divided by its calls is
 * one sample; the summary gives the median and the spread of the samples.</p>
 */
final class Timing {
    int warmupCalls = 500;
    double warmupSeconds = 2.0;
    int reps = 31;
    double minRepMs = 20.0;

    /** Keeps the JIT from discarding the results. */
    private static volatile double sink;

    static final class Summary {
        int calls;
        int reps;
        double medianUs, p25Us, p75Us, minUs, maxUs, cpuMedianUs;
    }

    Summary measure(BoofPipeline p, List<AssociatedTriple> obs) {
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        boolean cpu = mx.isCurrentThreadCpuTimeSupported();
        if (cpu && !mx.isThreadCpuTimeEnabled())
            mx.setThreadCpuTimeEnabled(true);

        long start = System.nanoTime();
        for (int done = 0; done < warmupCalls || System.nanoTime() - start < warmupSeconds * 1e9; done++)
            once(p, obs);

        // Calls per repetition from thread CPU time where there is one, so that a
        // moment of waiting for a core does not cut the count short.
        int calls = 1;
        while (true) {
            long c0 = cpu ? mx.getCurrentThreadCpuTime() : 0;
            long t0 = System.nanoTime();
            for (int c = 0; c < calls; c++)
                once(p, obs);
            long ns = cpu ? mx.getCurrentThreadCpuTime() - c0 : System.nanoTime() - t0;
            double ms = ns / 1e6;
            if (ms >= minRepMs)
                break;
            double grow = ms <= 0 ? 10 : 1.2 * minRepMs / ms;
            calls = (int) Math.min(Math.max(calls * 2L, (long) Math.ceil(calls * grow)), 1L << 30);
        }

        double[] wall = new double[reps];
        double[] cpuT = new double[reps];
        for (int r = 0; r < reps; r++) {
            long c0 = cpu ? mx.getCurrentThreadCpuTime() : 0;
            long t0 = System.nanoTime();
            for (int c = 0; c < calls; c++)
                once(p, obs);
            long t1 = System.nanoTime();
            long c1 = cpu ? mx.getCurrentThreadCpuTime() : 0;
            wall[r] = (t1 - t0) / 1e3 / calls;
            cpuT[r] = cpu ? (c1 - c0) / 1e3 / calls : Double.NaN;
        }

        Summary s = new Summary();
        s.calls = calls;
        s.reps = reps;
        Arrays.sort(wall);
        Arrays.sort(cpuT);
        s.medianUs = quantile(wall, 0.5);
        s.p25Us = quantile(wall, 0.25);
        s.p75Us = quantile(wall, 0.75);
        s.minUs = wall[0];
        s.maxUs = wall[reps - 1];
        s.cpuMedianUs = quantile(cpuT, 0.5);
        return s;
    }

    private static void once(BoofPipeline p, List<AssociatedTriple> obs) {
        if (!p.run(obs))
            throw new IllegalStateException("BoofCV " + p.method.boof + " reported failure");
        sink += p.tensor.T1.data[0] + p.point(0).w;
    }

    /** Linear interpolation between order statistics of a sorted array. */
    static double quantile(double[] sorted, double q) {
        double pos = q * (sorted.length - 1);
        int lo = (int) Math.floor(pos);
        int hi = Math.min(lo + 1, sorted.length - 1);
        return sorted[lo] + (pos - lo) * (sorted[hi] - sorted[lo]);
    }
}
