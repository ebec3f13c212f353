//! Robust estimation (solve_robust, inliers, robust_info) on the demo scene
//! with injected wrong matches, bit-identical to `tft solve --ransac`; the
//! robust errors; the named degeneracies and the diagnostics of a failed
//! solve; workspace_size and Problem::in_buffer.
mod common;

use common::*;
use std::path::PathBuf;
use std::process::Command;
use trifocal::{
    workspace_size, Diagnostic, Error, Problem, ResidualKind, Sampler, Setting, Solution, Work,
};

/// The demo scene with the view-3 measurements of some points and lines
/// taken from other correspondences (a cyclic shift: wrong matches), and
/// which ones are wrong.
struct Corrupted {
    pts: Vec<[f64; 6]>,
    segs: Vec<[f64; 12]>,
    bad_pts: Vec<bool>,
    bad_segs: Vec<bool>,
}

fn wrong_matches() -> Corrupted {
    let text = std::fs::read_to_string(demo_scene()).expect("bindings/demo_scene.txt");
    let (orig_p, orig_s) = parse_text(&text);
    let (mut pts, mut segs) = (orig_p.clone(), orig_s.clone());
    let (ip, il) = ([0usize, 4, 8, 13, 17, 21, 26], [1usize, 6, 11]);
    let mut bad_pts = vec![false; pts.len()];
    let mut bad_segs = vec![false; segs.len()];
    for k in 0..ip.len() {
        let (to, from) = (ip[k], ip[(k + ip.len() - 1) % ip.len()]);
        pts[to][4..6].copy_from_slice(&orig_p[from][4..6]);
        bad_pts[to] = true;
    }
    for k in 0..il.len() {
        let (to, from) = (il[k], il[(k + il.len() - 1) % il.len()]);
        segs[to][8..12].copy_from_slice(&orig_s[from][8..12]);
        bad_segs[to] = true;
    }
    Corrupted {
        pts,
        segs,
        bad_pts,
        bad_segs,
    }
}

fn loaded(c: &Corrupted) -> Problem {
    let mut p = Problem::new().unwrap();
    p.add_points(&c.pts).unwrap();
    p.add_lines(&c.segs).unwrap();
    p
}

#[test]
fn robust_rejects_wrong_matches() {
    let c = wrong_matches();
    let mut plain = loaded(&c);
    plain.solve().unwrap();
    plain.refine().unwrap();
    let mut p = loaded(&c);
    let s = p.solve_robust(2.0, 0.999, 1).unwrap();
    let inl = s.inliers.as_ref().expect("inliers after solve_robust");
    let info = s.robust_info.expect("robust_info after solve_robust");
    assert!(s.refine_info.is_some(), "the inliers are refined");
    let (mut good, mut kept) = (0, 0);
    for (i, &bad) in c.bad_pts.iter().enumerate() {
        if bad {
            assert!(
                s.point_residuals[i] > 10.0,
                "wrong match {i} is inconsistent"
            );
            assert!(!inl.points[i], "point {i} is a wrong match");
        } else {
            good += 1;
            kept += inl.points[i] as usize;
        }
    }
    for (j, &bad) in c.bad_segs.iter().enumerate() {
        if bad {
            assert!(
                s.line_residuals[j] > 10.0,
                "wrong line match {j} is inconsistent"
            );
            assert!(!inl.lines[j], "line {j} is a wrong match");
        } else {
            good += 1;
            kept += inl.lines[j] as usize;
        }
    }
    assert!(kept * 20 >= good * 19, "{kept} of {good} good ones kept");
    assert_eq!(
        info.inlier_points,
        inl.points.iter().filter(|&&b| b).count()
    );
    assert_eq!(info.inlier_lines, inl.lines.iter().filter(|&&b| b).count());
    assert!(info.samples >= info.required_samples && info.required_samples >= 1);
    assert!(info.models >= info.samples - info.degenerate_samples);
    assert!(s.residuals_refined.unwrap().points_rms < 1.0);
    assert!(plain.residuals(ResidualKind::Refined).unwrap().points_rms > 5.0);
    assert_eq!(p.robust_info().unwrap(), info);
    assert_eq!(&p.inliers().unwrap(), inl);
    // the same seed, the same bits; a plain solve drops the robust results
    let again = loaded(&c).solve_robust(2.0, 0.999, 1).unwrap();
    assert_eq!(again.tensor.map(f64::to_bits), s.tensor.map(f64::to_bits));
    let lin = p.solve().unwrap();
    assert!(lin.inliers.is_none() && lin.robust_info.is_none());
    assert!(matches!(p.inliers(), Err(Error::NotSolved(_))));
    assert!(matches!(p.robust_info(), Err(Error::NotSolved(_))));
}

fn assert_bits(what: &str, ours: &[f64], theirs: &[f64]) {
    assert_eq!(ours.len(), theirs.len(), "{what}: length");
    for (i, (a, b)) in ours.iter().zip(theirs).enumerate() {
        assert_eq!(
            a.to_bits(),
            b.to_bits(),
            "{what}[{i}]: Rust {a:e} vs CLI {b:e}"
        );
    }
}

fn compare_with_cli(cli: &PathBuf, c: &Corrupted, threshold: f64, seed: u64, extra: &[&str]) {
    let file = std::env::temp_dir().join(format!(
        "trifocal-rs-robust-{}-{seed}.txt",
        std::process::id()
    ));
    std::fs::write(&file, to_text(&c.pts, &c.segs)).unwrap();
    let out = Command::new(cli)
        .args([
            "solve",
            "--ransac",
            "--threshold",
            &format!("{threshold:?}"),
        ])
        .args(["--seed", &seed.to_string()])
        .args(extra)
        .arg(&file)
        .output()
        .expect("run the CLI");
    let _ = std::fs::remove_file(&file);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json = String::from_utf8(out.stdout).unwrap();
    let num = |k: &str| json_numbers(&json, k).unwrap_or_else(|| panic!("{k} in the JSON"));

    let mut p = loaded(c);
    let refine = !extra.contains(&"--no-refine");
    if !refine {
        p.set_option(Setting::MaxIterations(0)).unwrap();
    }
    if extra.contains(&"linear") {
        p.set_option(Setting::RansacSampler(Sampler::Linear))
            .unwrap();
    }
    let s: Solution = p.solve_robust(threshold, 0.999, seed).unwrap();
    assert_bits("tensor", &s.tensor, &num("tensor"));
    assert_bits("tensor_linear", &s.tensor_linear, &num("tensor_linear"));
    let cams: Vec<f64> = s.cameras.iter().flatten().copied().collect();
    assert_bits("cameras", &cams, &num("cameras"));
    let inl = s.inliers.unwrap();
    let mask: Vec<f64> = inl
        .points
        .iter()
        .chain(&inl.lines)
        .map(|&b| f64::from(u8::from(b)))
        .collect();
    assert_eq!(mask, num("inliers"));
    let info = s.robust_info.unwrap();
    assert_eq!(num("samples"), [info.samples as f64]);
    assert_eq!(num("degenerate_samples"), [info.degenerate_samples as f64]);
    assert_eq!(num("models"), [info.models as f64]);
    assert_eq!(num("inlier_points"), [info.inlier_points as f64]);
    assert_eq!(num("inlier_lines"), [info.inlier_lines as f64]);
    assert_bits("score", &[info.score], &num("score"));
    assert_eq!(num("required_samples"), [info.required_samples as f64]);
    let mut res = vec![s.residuals_linear.points_rms, s.residuals_linear.lines_rms];
    if let Some(r) = s.residuals_refined {
        res.extend([r.points_rms, r.lines_rms]);
    }
    assert_eq!(s.residuals_refined.is_some(), refine);
    assert_bits("residuals", &res, &num("residuals"));
}

#[test]
fn robust_bit_identical_to_cli() {
    let Some(cli) = std::env::var_os("TFT_CLI").map(PathBuf::from) else {
        eprintln!("skipped: TFT_CLI is not set (path of the tft executable)");
        return;
    };
    let c = wrong_matches();
    compare_with_cli(&cli, &c, 2.0, 1, &[]);
    compare_with_cli(&cli, &c, 3.5, 77, &["--no-refine"]);
    compare_with_cli(&cli, &c, 1.5, 12345, &["--sampler", "linear"]);
}

#[test]
fn robust_errors() {
    let c = wrong_matches();
    let mut p = loaded(&c);
    for t in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = p.solve_robust(t, 0.999, 1).unwrap_err();
        assert!(matches!(e, Error::BadThreshold(_)), "{t}: {e:?}");
        assert_eq!(e.code(), trifocal::sys::TFT_ERR_BAD_THRESHOLD);
        assert!(e.message().starts_with(trifocal::strerror(e.code())), "{e}");
        assert!(!e.is_degenerate());
    }
    for conf in [0.0, 1.0, 1.5, f64::NAN] {
        let e = p.solve_robust(2.0, conf, 1).unwrap_err();
        assert!(matches!(e, Error::BadConfidence(_)), "{conf}: {e:?}");
    }
    assert!(matches!(p.inliers(), Err(Error::NotSolved(_))));
    let mut few = Problem::new().unwrap();
    few.add_points(&c.pts[..6]).unwrap();
    assert!(matches!(
        few.solve_robust(2.0, 0.99, 1),
        Err(Error::TooFew(_))
    ));
    // u64 seeds are passed whole
    let mut q = loaded(&c);
    q.solve_robust(2.0, 0.999, u64::MAX).unwrap();
}

// ---- exact degenerate scenes ---------------------------------------------------

fn planar_points(n: usize) -> Vec<[f64; 6]> {
    let cams = cameras();
    let mut rng = Lcg(5);
    (0..n)
        .map(|_| {
            let (u, v) = (rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
            let x = [u, v, 0.3 * u - 0.2 * v];
            let mut row = [0.0; 6];
            for (k, cam) in cams.iter().enumerate() {
                row[2 * k..2 * k + 2].copy_from_slice(&project(cam, &x));
            }
            row
        })
        .collect()
}

fn concurrent_lines(m: usize) -> Vec<[f64; 12]> {
    let cams = cameras();
    let mut rng = Lcg(6);
    let x0 = [0.1, -0.2, 0.05];
    (0..m)
        .map(|_| {
            let d = random_point(&mut rng);
            let mut row = [0.0; 12];
            for (k, cam) in cams.iter().enumerate() {
                for (e, s) in [0.3, 1.0].into_iter().enumerate() {
                    let x = [x0[0] + s * d[0], x0[1] + s * d[1], x0[2] + s * d[2]];
                    row[4 * k + 2 * e..4 * k + 2 * e + 2].copy_from_slice(&project(cam, &x));
                }
            }
            row
        })
        .collect()
}

/// Points seen by cameras 1 and 2 with one centre: P2 = H P1.
fn coincident_centre_points(n: usize) -> Vec<[f64; 6]> {
    let mut cams = cameras();
    let h = [[1.0, 0.02, 15.0], [-0.02, 1.0, -10.0], [1e-5, 0.0, 1.0]];
    for r in 0..3 {
        for k in 0..4 {
            cams[1][4 * r + k] = (0..3).map(|j| h[r][j] * cams[0][4 * j + k]).sum();
        }
    }
    points(&cams, n, 7)
}

#[test]
fn named_degeneracies_and_their_diagnostics() {
    let mut p = Problem::new().unwrap();
    p.add_points(&planar_points(25)).unwrap();
    let e = p.solve().unwrap_err();
    assert!(matches!(e, Error::Planar(_)), "{e:?}");
    assert!(e.is_degenerate() && e.message().starts_with(trifocal::strerror(e.code())));
    let d = p.diagnostics().unwrap(); // measured by the failed solve
    assert!(d.null_gap < 1e-9, "{d:?}");
    assert!(
        d.homography_12.max(d.homography_13).max(d.homography_23) < 1e-6,
        "{d:?}"
    );
    assert!(d.image_collinearity > 1.0, "{d:?}");
    assert!(matches!(p.tensor(), Err(Error::NotSolved(_))));
    // every sample of it is degenerate too
    p.set_option(Setting::RansacSampler(Sampler::Linear))
        .unwrap();
    let e = p.solve_robust(2.0, 0.99, 1).unwrap_err();
    assert!(
        matches!(e, Error::NoGoodSample(_)) && e.is_degenerate(),
        "{e:?}"
    );

    let mut q = Problem::new().unwrap();
    q.add_lines(&concurrent_lines(16)).unwrap();
    let e = q.solve().unwrap_err();
    assert!(matches!(e, Error::Concurrent(_)), "{e:?}");
    assert!(q.diagnostic(Diagnostic::LineConcurrency).unwrap() < 1e-6);

    let mut r = Problem::new().unwrap();
    r.add_points(&coincident_centre_points(20)).unwrap();
    let e = r.solve().unwrap_err();
    assert!(matches!(e, Error::CoincidentCentres(_)), "{e:?}");
    let d = r.diagnostics().unwrap();
    assert!(d.homography_12 < 1e-6, "{d:?}");
    assert!(d.homography_13 > 1.0 && d.homography_23 > 1.0, "{d:?}");

    // a good solve: the null-space indicators are singular value ratios
    let mut g = loaded(&wrong_matches());
    assert!(matches!(g.diagnostics(), Err(Error::NotSolved(_))));
    let sv = g.solve().unwrap().singular_values;
    let d = g.diagnostics().unwrap();
    assert!((d.null_gap - sv[25] / sv[0]).abs() <= 1e-12 * d.null_gap);
    assert!((d.sv_ratio - sv[26] / sv[25]).abs() <= 1e-12 * d.sv_ratio);
    assert_eq!(g.diagnostic(Diagnostic::SvRatio).unwrap(), d.sv_ratio);
}

#[test]
fn workspace_size_and_in_buffer() {
    let c = wrong_matches();
    let (n, m) = (c.pts.len(), c.segs.len());
    let solve = workspace_size(n, m, Work::Solve).unwrap();
    let refine = workspace_size(n, m, Work::Refine).unwrap();
    let robust = workspace_size(n, m, Work::Robust).unwrap();
    assert!(solve > 0 && solve <= refine && refine < robust);
    assert!(workspace_size(10 * n, m, Work::Refine).unwrap() > refine);
    assert!(matches!(
        workspace_size(usize::MAX / 2, 0, Work::Solve),
        Err(Error::InvalidArgument(_))
    ));
    // the same bits as a heap handle
    let heap = loaded(&c).solve_robust(2.0, 0.999, 3).unwrap();
    let mut p = Problem::in_buffer(n, m, Work::Robust).unwrap();
    p.add_points(&c.pts).unwrap();
    p.add_lines(&c.segs).unwrap();
    let s = p.solve_robust(2.0, 0.999, 3).unwrap();
    assert_eq!(s.tensor.map(f64::to_bits), heap.tensor.map(f64::to_bits));
    assert_eq!(s.inliers, heap.inliers);
    // moved to another thread with its buffer
    let t = std::thread::spawn(move || p.tensor().unwrap())
        .join()
        .unwrap();
    assert_eq!(t.map(f64::to_bits), heap.tensor.map(f64::to_bits));
    // sized for 10 points: more input is out of memory, nothing is added
    let mut q = Problem::in_buffer(10, 0, Work::Solve).unwrap();
    let many: Vec<[f64; 6]> = (0..200).flat_map(|_| c.pts.iter().copied()).collect();
    assert!(matches!(q.add_points(&many), Err(Error::NoMem(_))));
    assert_eq!(q.point_count(), 0);
    q.add_points(&c.pts[10..20]).unwrap();
    let mut r = Problem::new().unwrap();
    r.add_points(&c.pts[10..20]).unwrap();
    assert_eq!(q.solve().unwrap().tensor, r.solve().unwrap().tensor);
}
