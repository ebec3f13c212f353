//! The covariances of a refined solution: `Problem::covariances` equals
//! the C CLI's `"covariance"` JSON (`$TFT_CLI solve --covariance`, skipped
//! with a message without TFT_CLI) and `Problem::covariance` kind by kind;
//! the blocks are symmetric with the null directions the library
//! documents and scale with sigma^2; the transfer's covariance is the
//! tensor's through eq. 7 (central differences of `transfer_point`); the
//! undefined blocks are `None` in `Covariance` and `Error::AtInfinity` /
//! `Error::NotSolved` kind by kind.
mod common;

use common::*;
use std::path::{Path, PathBuf};
use std::process::Command;
use trifocal::{sys, transfer_point, Covariance, CovarianceKind as K, Error, Problem, Setting};

fn refined(text: &str) -> Problem {
    let mut p = Problem::new().unwrap();
    p.add_text(text).unwrap();
    p.solve().unwrap();
    p.refine().unwrap();
    p
}

fn demo_text() -> String {
    std::fs::read_to_string(demo_scene()).expect("bindings/demo_scene.txt")
}

fn max_abs(a: &[f64]) -> f64 {
    a.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// |a - b| <= rel * max|b|, entry by entry.
fn close(a: &[f64], b: &[f64], rel: f64) -> bool {
    let big = max_abs(b);
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= rel * big)
}

// ---- the C CLI's JSON ----------------------------------------------------------

/// The text of the `"covariance": {...}` member of the CLI's output.
fn cli_covariance(cli: &Path, file: &Path, args: &[&str]) -> String {
    let out = Command::new(cli)
        .args(["solve", "--covariance"])
        .args(args)
        .arg(file)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", cli.display()));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json = String::from_utf8(out.stdout).unwrap();
    // "covariance": true among the options comes first; the member is an object
    let at = json.find("\"covariance\": {").expect("a covariance member");
    json[at..].to_string()
}

/// The `"points"` array of the covariance member: null or 9 numbers each.
fn json_points(cov: &str) -> Vec<Option<Vec<f64>>> {
    let start = cov.find("\"points\": [").unwrap() + "\"points\": [".len();
    let (mut out, mut depth, mut item) = (Vec::new(), 0, String::new());
    for c in cov[start..].chars() {
        match c {
            '[' => depth += 1,
            ']' if depth == 0 => break,
            ']' => depth -= 1,
            ',' if depth == 0 => {
                out.push(std::mem::take(&mut item));
                continue;
            }
            _ => {}
        }
        item.push(c);
    }
    out.push(item);
    out.iter()
        .map(|s| {
            let v: Vec<f64> = s
                .split(|c: char| "[], \n".contains(c))
                .filter_map(|t| t.parse().ok())
                .collect();
            match s.trim() {
                "null" => None,
                _ => Some(v),
            }
        })
        .collect()
}

fn same_block(got: Option<&[f64]>, want: Option<Vec<f64>>, what: &str) {
    match (got, want) {
        (None, None) => {}
        (Some(g), Some(w)) => assert!(close(g, &w, 1e-12), "{what}"),
        (g, w) => panic!("{what}: binding {g:?}, CLI {w:?}"),
    }
}

/// A JSON member's numbers, None for null.
fn member(cov: &str, key: &str) -> Option<Vec<f64>> {
    json_numbers(cov, key).filter(|v| !v.is_empty())
}

fn same_as_cli(c: &Covariance, cov: &str) {
    same_block(Some(&[c.sigma]), member(cov, "sigma"), "sigma");
    same_block(
        c.sigma_estimated.as_ref().map(std::slice::from_ref),
        member(cov, "sigma_estimated"),
        "sigma_estimated",
    );
    same_block(Some(&c.tensor), member(cov, "tensor"), "tensor");
    same_block(c.e21.as_ref().map(|e| &e[..]), member(cov, "e21"), "e21");
    same_block(c.e31.as_ref().map(|e| &e[..]), member(cov, "e31"), "e31");
    same_block(Some(&c.cameras), member(cov, "cameras"), "cameras");
    let pts = json_points(cov);
    assert_eq!(pts.len(), c.points.len());
    for (i, (g, w)) in c.points.iter().zip(pts).enumerate() {
        same_block(g.as_ref().map(|x| &x[..]), w, &format!("point {i}"));
    }
}

#[test]
fn covariances_equal_the_cli() {
    let Some(cli) = std::env::var_os("TFT_CLI").map(PathBuf::from) else {
        eprintln!("skipped: TFT_CLI is not set (path of the tft executable)");
        return;
    };
    let file = demo_scene();
    let mut p = refined(&demo_text());
    same_as_cli(&p.covariances().unwrap(), &cli_covariance(&cli, &file, &[]));
    p.set_option(Setting::NoiseSigma(0.5)).unwrap();
    let c = p.covariances().unwrap();
    assert_eq!(c.sigma, 0.5);
    same_as_cli(&c, &cli_covariance(&cli, &file, &["--sigma", "0.5"]));

    // wrong matches: the inliers' refinement, null for the outliers
    let (mut pts, segs) = parse_text(&demo_text());
    let bad = [3usize, 9, 17, 25];
    let orig = pts.clone();
    for k in 0..bad.len() {
        pts[bad[k]][4..6].copy_from_slice(&orig[bad[(k + 3) % 4]][4..6]);
    }
    let tmp = std::env::temp_dir().join(format!("trifocal-rs-cov-{}.txt", std::process::id()));
    std::fs::write(&tmp, to_text(&pts, &segs)).unwrap();
    let mut q = Problem::new().unwrap();
    q.add_points(&pts).unwrap();
    q.add_lines(&segs).unwrap();
    let sol = q.solve_robust(2.0, 0.999, 1).unwrap();
    let c = q.covariances().unwrap();
    let inl = sol.inliers.unwrap().points;
    assert!(bad.iter().all(|&i| !inl[i]));
    for (i, x) in c.points.iter().enumerate() {
        assert_eq!(x.is_some(), inl[i], "point {i}");
    }
    same_as_cli(&c, &cli_covariance(&cli, &tmp, &["--ransac"]));
    let _ = std::fs::remove_file(&tmp);
    eprintln!("covariances equal the CLI's: demo, --sigma 0.5, --ransac");
}

// ---- kind by kind, properties -----------------------------------------------------

#[test]
fn kinds_sizes_and_the_struct_agree() {
    let sizes: Vec<usize> = [
        K::Tensor,
        K::E21,
        K::E31,
        K::Cameras,
        K::Point,
        K::Sigma,
        K::SigmaEstimated,
    ]
    .iter()
    .map(|k| k.size())
    .collect();
    assert_eq!(sizes, [729, 4, 4, 576, 9, 1, 1]);
    let mut p = refined(&demo_text());
    let c = p.covariances().unwrap();
    assert_eq!(p.covariance(K::Tensor, 0).unwrap(), c.tensor.to_vec());
    assert_eq!(p.covariance(K::Cameras, 0).unwrap(), c.cameras.to_vec());
    assert_eq!(p.covariance(K::E21, 0).unwrap(), c.e21.unwrap().to_vec());
    assert_eq!(p.covariance(K::E31, 0).unwrap(), c.e31.unwrap().to_vec());
    assert_eq!(c.points.len(), p.point_count());
    for (i, x) in c.points.iter().enumerate() {
        assert_eq!(p.covariance(K::Point, i).unwrap(), x.unwrap().to_vec());
    }
    assert_eq!(p.covariance(K::Sigma, 0).unwrap(), [c.sigma]);
    assert_eq!(c.sigma_estimated, Some(c.sigma)); // no NoiseSigma given
    let mut into = [0.0; 9];
    p.covariance_into(K::Point, 4, &mut into).unwrap();
    assert_eq!(Some(into), c.points[4]);
    // the same numbers as the C calls on the raw handle
    let mut raw = [0.0; 729];
    // SAFETY: a live handle and 729 writable doubles.
    let rc =
        unsafe { sys::tft_get_covariance(p.as_raw(), sys::TFT_COV_TENSOR, 0, raw.as_mut_ptr()) };
    assert_eq!(rc, sys::TFT_OK);
    assert!(raw
        .iter()
        .zip(&c.tensor)
        .all(|(a, b)| a.to_bits() == b.to_bits()));
}

fn symmetric(c: &[f64], k: usize) -> bool {
    let big = max_abs(c);
    (0..k).all(|r| (0..r).all(|s| (c[k * r + s] - c[k * s + r]).abs() <= 1e-13 * big))
}

fn null_direction(c: &[f64], x: &[f64]) -> bool {
    let k = x.len();
    let big = max_abs(c) * max_abs(x);
    (0..k).all(|r| (0..k).map(|s| c[k * r + s] * x[s]).sum::<f64>().abs() <= 1e-12 * big)
}

#[test]
fn symmetric_with_the_documented_null_directions() {
    let mut p = refined(&demo_text());
    let c = p.covariances().unwrap();
    assert!(symmetric(&c.tensor, 27) && symmetric(&c.cameras, 24));
    assert!(symmetric(&c.e21.unwrap(), 2) && symmetric(&c.e31.unwrap(), 2));
    for x in &c.points {
        let x = x.unwrap();
        assert!(symmetric(&x, 3) && x[0] > 0.0 && x[4] > 0.0 && x[8] > 0.0);
    }
    // the unit tensor, and the unit P2 and P3, are null directions
    assert!(null_direction(&c.tensor, &p.tensor().unwrap()));
    let cams = p.cameras().unwrap();
    for v in 1..3 {
        let mut x = [0.0; 24];
        x[12 * (v - 1)..12 * v].copy_from_slice(&cams[v]);
        assert!(null_direction(&c.cameras, &x), "P{}", v + 1);
    }
}

#[test]
fn covariances_scale_with_sigma_squared() {
    let mut p = refined(&demo_text());
    let est = p.covariances().unwrap();
    p.set_option(Setting::NoiseSigma(0.25)).unwrap(); // read when asked
    let c = p.covariances().unwrap();
    assert_eq!((c.sigma, c.sigma_estimated), (0.25, est.sigma_estimated));
    let k = (0.25 / est.sigma).powi(2);
    let scaled: Vec<f64> = est.tensor.iter().map(|x| k * x).collect();
    assert!(close(&c.tensor, &scaled, 1e-13));
    let scaled: Vec<f64> = est.points[7].unwrap().iter().map(|x| k * x).collect();
    assert!(close(&c.points[7].unwrap(), &scaled, 1e-13));
}

#[test]
fn errors_of_the_covariances() {
    let mut p = Problem::new().unwrap();
    p.add_text(demo_text()).unwrap();
    p.solve().unwrap();
    assert!(matches!(p.covariances(), Err(Error::NotSolved(_))));
    assert!(matches!(
        p.covariance(K::Tensor, 0),
        Err(Error::NotSolved(_))
    ));
    assert!(matches!(
        p.transfer_point_cov(&[1.0, 2.0], &[3.0, 4.0], None),
        Err(Error::NotSolved(_))
    ));
    p.refine().unwrap();
    let n = p.point_count();
    let e = p.covariance(K::Point, n).unwrap_err();
    assert!(
        matches!(e, Error::InvalidArgument(_)) && e.message().contains("beyond"),
        "{e}"
    );
    assert!(matches!(
        p.covariance(K::E21, 1),
        Err(Error::InvalidArgument(_))
    ));
    assert!(matches!(
        p.covariance_into(K::Point, 0, &mut [0.0; 8]),
        Err(Error::InvalidArgument(_))
    ));
    let mut asym = [0.0; 16];
    for k in 0..4 {
        asym[5 * k] = 1.0;
    }
    asym[1] = 0.5;
    let e = p
        .transfer_point_cov(&[1.0, 2.0], &[3.0, 4.0], Some(&asym))
        .unwrap_err();
    assert!(matches!(e, Error::InvalidArgument(_)) && e.message().contains("symmetric"));
    assert!(matches!(
        p.transfer_point_cov(&[f64::NAN, 2.0], &[3.0, 4.0], None),
        Err(Error::NonFinite(_))
    ));
    p.add_point(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]).unwrap(); // no refined solution now
    assert!(matches!(
        p.covariance(K::Cameras, 0),
        Err(Error::NotSolved(_))
    ));
}

// ---- transfer with covariance --------------------------------------------------

/// 2 x k J times k x k C times J^T.
fn sandwich(j: &[f64], c: &[f64], k: usize) -> [f64; 4] {
    let mut out = [0.0; 4];
    for r in 0..2 {
        for s in 0..2 {
            for a in 0..k {
                for b in 0..k {
                    out[2 * r + s] += j[k * r + a] * c[k * a + b] * j[k * s + b];
                }
            }
        }
    }
    out
}

#[test]
fn transfer_cov_is_the_tensors_through_eq7() {
    let text = demo_text();
    let (pts, _) = parse_text(&text);
    let mut p = refined(&text);
    let t = p.tensor().unwrap();
    let ct = p.covariance(K::Tensor, 0).unwrap();
    for i in [0usize, 11, 23] {
        let x1 = [pts[i][0] + 3.0, pts[i][1] - 2.0];
        let x2 = [pts[i][2] + 2.5, pts[i][3] - 1.5];
        let (x3, c3) = p.transfer_point_cov(&x1, &x2, None).unwrap();
        assert_eq!(x3, transfer_point(&t, &x1, &x2).unwrap());
        // d x3 / d T and d x3 / d(x1, x2) by central differences
        let mut jt = vec![0.0; 54];
        for k in 0..27 {
            let h = 1e-6 * t[k].abs();
            let (mut a, mut b) = (t, t);
            a[k] += h;
            b[k] -= h;
            let (ya, yb) = (
                transfer_point(&a, &x1, &x2).unwrap(),
                transfer_point(&b, &x1, &x2).unwrap(),
            );
            for r in 0..2 {
                jt[27 * r + k] = (ya[r] - yb[r]) / (2.0 * h);
            }
        }
        assert!(close(&c3, &sandwich(&jt, &ct, 27), 1e-5), "{c3:?}");
        let mut jx = vec![0.0; 8];
        for k in 0..4 {
            let (mut a, mut b) = ([x1[0], x1[1], x2[0], x2[1]], [x1[0], x1[1], x2[0], x2[1]]);
            a[k] += 1e-4;
            b[k] -= 1e-4;
            let ya = transfer_point(&t, &[a[0], a[1]], &[a[2], a[3]]).unwrap();
            let yb = transfer_point(&t, &[b[0], b[1]], &[b[2], b[3]]).unwrap();
            for r in 0..2 {
                jx[4 * r + k] = (ya[r] - yb[r]) / 2e-4;
            }
        }
        let s2 = 0.09;
        let mut c12 = [0.0; 16];
        for k in 0..4 {
            c12[5 * k] = s2;
        }
        c12[2] = 0.5 * s2; // x1 and x2 correlated
        c12[8] = 0.5 * s2;
        let (y3, d3) = p.transfer_point_cov(&x1, &x2, Some(&c12)).unwrap();
        assert_eq!(y3, x3);
        let extra: Vec<f64> = d3.iter().zip(&c3).map(|(a, b)| a - b).collect();
        assert!(close(&extra, &sandwich(&jx, &c12, 4), 1e-5), "{extra:?}");
    }
}

// ---- at infinity -----------------------------------------------------------------

/// A noise-free scene in which camera 2 moved parallel to camera 1's image
/// plane (e21 at infinity, e31 finite) and point 0 is a direction, seen
/// exactly and refined from the truth.
#[test]
fn at_infinity_is_none_and_error_at_infinity() {
    let centres = [[0.0, 0.0, 0.0], [0.5, 0.0, 0.0], [0.2, 0.3, 1.0]];
    let cams = centres.map(|c| camera(700.0, [320.0, 240.0], [0.0; 3], [-c[0], -c[1], -c[2]]));
    let proj_h = |p: &[f64; 12], x: &[f64; 4]| -> [f64; 2] {
        let h: Vec<f64> = (0..3)
            .map(|r| (0..4).map(|c| p[4 * r + c] * x[c]).sum())
            .collect();
        [h[0] / h[2], h[1] / h[2]]
    };
    let mut rng = Lcg(5);
    let mut xh: Vec<[f64; 4]> = (0..12)
        .map(|_| {
            [
                rng.range(-2.0, 2.0),
                rng.range(-2.0, 2.0),
                rng.range(4.0, 8.0),
                1.0,
            ]
        })
        .collect();
    xh[0] = [0.1, 0.05, 1.0, 0.0]; // a direction
    let pts: Vec<[f64; 6]> = xh
        .iter()
        .map(|x| {
            let mut row = [0.0; 6];
            for v in 0..3 {
                row[2 * v..2 * v + 2].copy_from_slice(&proj_h(&cams[v], x));
            }
            row
        })
        .collect();
    let mut lh = Vec::new();
    let mut segs = Vec::new();
    for _ in 0..4 {
        let a = [
            rng.range(-2.0, 2.0),
            rng.range(-2.0, 2.0),
            rng.range(4.0, 8.0),
            1.0,
        ];
        let b = [
            a[0] + rng.range(-1.5, 1.5),
            a[1] + rng.range(-1.5, 1.5),
            a[2] + 1.0,
            1.0,
        ];
        let mut row = [0.0; 12];
        for v in 0..3 {
            row[4 * v..4 * v + 2].copy_from_slice(&proj_h(&cams[v], &a));
            row[4 * v + 2..4 * v + 4].copy_from_slice(&proj_h(&cams[v], &b));
        }
        segs.push(row);
        lh.push([a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]]);
    }
    let mut p = Problem::new().unwrap();
    p.add_points(&pts).unwrap();
    p.add_lines(&segs).unwrap();
    p.set_option(Setting::NoiseSigma(1.0)).unwrap();
    p.set_cameras(&cams).unwrap();
    p.set_points_h(&xh).unwrap();
    p.set_lines_h(&lh).unwrap();
    p.refine().unwrap();
    let (e21, e31) = p.epipoles().unwrap();
    assert!(e21[2].abs() < 1e-12 && e31[2] == 1.0, "{e21:?} {e31:?}");
    let finite = p.points_with_finite().unwrap().1;
    assert!(!finite[0] && finite[1..].iter().all(|&f| f));
    let e = p.covariance(K::E21, 0).unwrap_err();
    assert!(matches!(e, Error::AtInfinity(_)), "{e:?}");
    assert_eq!(e.code(), sys::TFT_ERR_AT_INFINITY);
    assert!(e.message().starts_with(trifocal::strerror(21)) && e.message().contains("e21"));
    assert_eq!(e.family(), e, "its own family");
    assert!(!e.is_degenerate());
    assert!(matches!(
        p.covariance(K::Point, 0),
        Err(Error::AtInfinity(_))
    ));
    let c = p.covariances().unwrap();
    assert!(c.e21.is_none() && c.e31.is_some());
    assert!(c.points[0].is_none() && c.points[1..].iter().all(Option::is_some));
    assert_eq!(c.sigma, 1.0);
    assert!(c.sigma_estimated.unwrap() < 1e-9); // exact data
}
