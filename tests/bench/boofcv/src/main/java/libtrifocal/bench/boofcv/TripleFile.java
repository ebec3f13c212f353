package libtrifocal.bench.boofcv;

import boofcv.struct.geo.AssociatedTriple;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * A correspondence file in the DESIGN.md text format, points only.
 *
 * <p>{@code p x1 y1 x2 y2 x3 y3} lines become point triples; {@code l ...} lines
 * (segments) are counted and skipped, since BoofCV's trifocal estimators take
 * point triples alone. {@code #} starts a comment. A malformed line is an error
 * that names the file and the line.</p>
 */
final class TripleFile {
    final String name;
    final List<AssociatedTriple> points;
    final int linesIgnored;

    private TripleFile(String name, List<AssociatedTriple> points, int linesIgnored) {
        this.name = name;
        this.points = Collections.unmodifiableList(points);
        this.linesIgnored = linesIgnored;
    }

    static TripleFile read(String file) throws IOException {
        List<AssociatedTriple> pts = new ArrayList<>();
        int lines = 0;
        int lineNo = 0;
        try (BufferedReader in = Files.newBufferedReader(Path.of(file), StandardCharsets.UTF_8)) {
            String raw;
            while ((raw = in.readLine()) != null) {
                lineNo++;
                int hash = raw.indexOf('#');
                String text = (hash >= 0 ? raw.substring(0, hash) : raw).trim();
                if (text.isEmpty())
                    continue;
                String[] tok = text.split("\\s+");
                switch (tok[0]) {
                    case "p": {
                        double[] v = numbers(tok, 6, file, lineNo);
                        pts.add(new AssociatedTriple().setTo(v[0], v[1], v[2], v[3], v[4], v[5]));
                        break;
                    }
                    case "l":
                        numbers(tok, 12, file, lineNo);
                        lines++;
                        break;
                    default:
                        throw new IllegalArgumentException(file + ":" + lineNo
                                + ": expected 'p' or 'l', found '" + tok[0] + "'");
                }
            }
        }
        return new TripleFile(file, pts, lines);
    }

    private static double[] numbers(String[] tok, int count, String file, int lineNo) {
        if (tok.length != count + 1)
            throw new IllegalArgumentException(file + ":" + lineNo + ": '" + tok[0] + "' needs "
                    + count + " numbers, found " + (tok.length - 1));
        double[] v = new double[count];
        for (int i = 0; i < count; i++) {
            try {
                v[i] = Double.parseDouble(tok[i + 1]);
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException(file + ":" + lineNo + ": not a number: '"
                        + tok[i + 1] + "'");
            }
            if (!Double.isFinite(v[i]))
                throw new IllegalArgumentException(file + ":" + lineNo + ": not finite: '"
                        + tok[i + 1] + "'");
        }
        return v;
    }
}
