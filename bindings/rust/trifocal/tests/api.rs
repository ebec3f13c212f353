//! The rest of the safe API: demo scene, refinement, free functions, threads.
mod common;

use common::*;
use trifocal::{
    epipoles_from_tensor, fundamental_from_tensor, tensor_from_cameras, tensor_transform,
    transfer_line, transfer_point, CameraMethod, EpipoleMethod, OptionKey, Problem, ResidualKind,
    Setting, Termination,
};

fn demo_problem() -> Problem {
    let text = std::fs::read_to_string(demo_scene()).expect("bindings/demo_scene.txt");
    let mut p = Problem::new().unwrap();
    p.add_text(text).unwrap();
    p
}

#[test]
fn version_matches_header() {
    use trifocal::sys;
    assert_eq!(trifocal::version(), sys::TFT_VERSION_STRING);
    assert_eq!(trifocal::version(), env!("CARGO_PKG_VERSION"));
    let number =
        sys::TFT_VERSION_MAJOR * 1_000_000 + sys::TFT_VERSION_MINOR * 1000 + sys::TFT_VERSION_PATCH;
    assert_eq!(trifocal::version_number(), number);
    assert_eq!(trifocal::abi_version(), sys::TFT_ABI_VERSION);
}

#[test]
fn demo_scene_solve_and_refine() {
    let mut p = demo_problem();
    assert_eq!((p.point_count(), p.line_count()), (30, 15));
    let sol = p.solve().unwrap();
    let lin = sol.residuals_linear;
    // 0.5 px noise: residuals of that order
    assert!(lin.points_rms > 0.05 && lin.points_rms < 2.0, "{lin:?}");
    assert!(lin.lines_rms > 0.05 && lin.lines_rms < 2.0, "{lin:?}");
    assert!(sol.residuals_refined.is_none() && sol.refine_info.is_none());
    assert_eq!(sol.points.len(), 30);
    assert_eq!(sol.lines.len(), 15);
    assert_eq!(sol.point_residuals.len(), 30);
    assert_eq!(sol.line_residuals.len(), 15);
    assert!(sol.singular_values.windows(2).all(|w| w[0] >= w[1]));

    let info = p.refine().unwrap();
    assert!(info.iterations >= 1);
    assert!(info.final_cost < info.initial_cost, "{info:?}");
    assert_ne!(info.termination, Termination::Failure);
    assert_eq!(p.refine_info().unwrap(), info);
    let refined = p.residuals(ResidualKind::Refined).unwrap();
    assert!(
        refined.points_rms <= lin.points_rms + 1e-12,
        "{refined:?} vs {lin:?}"
    );
    // the linear residuals stay readable
    assert_eq!(p.residuals(ResidualKind::Linear).unwrap(), lin);
    let after = p.solution().unwrap();
    assert_eq!(after.residuals(), refined);
    assert_eq!(after.refine_info, Some(info));
    // refined tensor belongs to the refined cameras
    let t = tensor_from_cameras(&after.cameras[0], &after.cameras[1], &after.cameras[2]).unwrap();
    assert!(max_diff_up_to_sign(&t, &after.tensor) < 1e-9);
}

#[test]
fn options_change_the_solution() {
    let mut d = demo_problem();
    let base = d.solve().unwrap().tensor;
    // the equation count and epipole method the library does not default to
    let eq = if d.option(OptionKey::EquationsPerPoint).unwrap() == 9.0 {
        4
    } else {
        9
    };
    let ep = if d.option(OptionKey::Epipoles).unwrap() == 0.0 {
        EpipoleMethod::Algebraic
    } else {
        EpipoleMethod::Paper
    };
    for s in [
        Setting::EquationsPerPoint(eq),
        Setting::Epipoles(ep),
        Setting::PointReweight(2),
        Setting::CameraMethod(CameraMethod::ClosedForm),
        Setting::CameraMethod(CameraMethod::Direct),
    ] {
        let mut p = demo_problem();
        p.set_option(s).unwrap();
        let t = p.solve().unwrap().tensor;
        assert!(
            max_diff_up_to_sign(&t, &base) < 0.1,
            "{s:?}: close to the default"
        );
        assert!(t != base, "{s:?}: not identical to the default");
    }
}

#[test]
fn free_functions_agree_with_problem() {
    let cams = cameras();
    let pts = points(&cams, 8, 31);
    let mut p = Problem::new().unwrap();
    p.add_points(&pts).unwrap();
    let sol = p.solve().unwrap();
    let t = sol.tensor;

    let (e21, e31) = epipoles_from_tensor(&t).unwrap();
    assert!(max_diff_up_to_sign(&e21, &sol.e21) < 1e-6 * e21[0].abs().max(1.0));
    assert!(max_diff_up_to_sign(&e31, &sol.e31) < 1e-6 * e31[0].abs().max(1.0));
    let (f21, f31) = fundamental_from_tensor(&t).unwrap();
    assert!(max_diff_up_to_sign(&f21, &sol.f21) < 1e-8);
    assert!(max_diff_up_to_sign(&f31, &sol.f31) < 1e-8);

    // point transfer reproduces view 3 (exact data)
    for r in &pts {
        let x3 = transfer_point(&t, &[r[0], r[1]], &[r[2], r[3]]).unwrap();
        assert!(
            (x3[0] - r[4]).abs() < 1e-6 && (x3[1] - r[5]).abs() < 1e-6,
            "{x3:?} vs {r:?}"
        );
    }
    // x2^T F21 x1 = 0
    for r in &pts {
        let (x1, x2) = ([r[0], r[1], 1.0], [r[2], r[3], 1.0]);
        let v: f64 = (0..3)
            .map(|i| (0..3).map(|j| x2[i] * f21[3 * i + j] * x1[j]).sum::<f64>())
            .sum();
        assert!(v.abs() < 1e-6, "{v}");
    }
    // line transfer: the line through two points of view 1 comes back
    let segs = lines(&cams, 1, 5);
    let s = segs[0];
    let line = |a: [f64; 2], b: [f64; 2]| [a[1] - b[1], b[0] - a[0], a[0] * b[1] - a[1] * b[0]];
    let l2 = line([s[4], s[5]], [s[6], s[7]]);
    let l3 = line([s[8], s[9]], [s[10], s[11]]);
    let l1 = transfer_line(&t, &l2, &l3).unwrap();
    for e in 0..2 {
        let (x, y) = (s[2 * e], s[2 * e + 1]);
        let d = (l1[0] * x + l1[1] * y + l1[2]) / l1[0].hypot(l1[1]);
        assert!(
            d.abs() < 1e-6,
            "endpoint {e} is {d} px off the transferred line"
        );
    }
    // identity change of coordinates keeps the tensor
    let id = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let t2 = tensor_transform(&t, &id, &id, &id).unwrap();
    assert!(max_diff_up_to_sign(&t2, &t) < 1e-14);
    assert!(matches!(
        tensor_transform(&t, &[0.0; 9], &id, &id),
        Err(trifocal::Error::Degenerate(_))
    ));
}

#[test]
fn structure_getters_and_setters() {
    let cams = cameras();
    let mut p = Problem::new().unwrap();
    p.add_points(&points(&cams, 9, 51)).unwrap();
    p.add_lines(&lines(&cams, 3, 52)).unwrap();
    let sol = p.solve().unwrap();
    let xh = p.points_h().unwrap();
    let lh = p.lines_h().unwrap();
    assert_eq!((xh.len(), lh.len()), (9, 3));
    for (x, e) in xh.iter().zip(&sol.points) {
        let n: f64 = x.iter().map(|v| v * v).sum::<f64>().sqrt();
        assert!((n - 1.0).abs() < 1e-12 && x[3] >= 0.0);
        for k in 0..3 {
            assert!((x[k] / x[3] - e[k]).abs() < 1e-6 * e[k].abs().max(1.0));
        }
    }
    // restart from the solved cameras and structure, then refine
    let mut q = Problem::new().unwrap();
    q.add_points(&points(&cams, 9, 51)).unwrap();
    q.add_lines(&lines(&cams, 3, 52)).unwrap();
    q.set_cameras(&sol.cameras).unwrap();
    q.set_points_h(&xh).unwrap();
    q.set_lines_h(&lh).unwrap();
    let flat: Vec<f64> = sol.cameras.iter().flatten().copied().collect();
    q.set_cameras_flat(&flat).unwrap();
    let info = q.refine().unwrap();
    assert!(info.final_cost < 1e-10, "{info:?}");
    // the cameras' frame becomes P1 = [I | 0]
    let mut r = Problem::new().unwrap();
    r.add_points(&points(&cams, 9, 51)).unwrap();
    r.set_cameras(&cams).unwrap();
    let got = r.cameras().unwrap();
    assert_eq!(
        got[0],
        [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0]
    );
    let t = tensor_from_cameras(&got[0], &got[1], &got[2]).unwrap();
    assert!(
        max_diff_up_to_sign(
            &t,
            &tensor_from_cameras(&cams[0], &cams[1], &cams[2]).unwrap()
        ) < 1e-9
    );
}

#[test]
fn empty_outputs_and_inputs_are_null() {
    // Lines only: every point array has length 0 and goes to C as NULL.
    let cams = cameras();
    let segs = lines(&cams, 14, 71);
    let mut p = Problem::new().unwrap();
    p.add_lines(&segs).unwrap();
    let sol = p.solve().unwrap();
    assert!(sol.points.is_empty() && sol.points_finite.is_empty());
    assert!(sol.point_residuals.is_empty() && sol.line_residuals.len() == 14);
    assert!(p.points_h().unwrap().is_empty());
    p.set_cameras(&sol.cameras).unwrap();
    p.set_points_h(&[]).unwrap();
    p.set_lines_h(&p.lines_h().unwrap()).unwrap();
    p.refine().unwrap();
    // Points only: the line arrays.
    let mut q = Problem::new().unwrap();
    q.add_points(&points(&cams, 8, 72)).unwrap();
    let sol = q.solve().unwrap();
    assert!(sol.lines.is_empty() && sol.line_residuals.is_empty());
    assert!(q.lines_h().unwrap().is_empty());
    q.set_cameras(&sol.cameras).unwrap();
    q.set_lines_h(&[]).unwrap();
    q.refine().unwrap();
}

#[test]
fn lines_given_by_points_end_to_end() {
    // Exact points along each segment, a different number in each view, so
    // that the views only come out right if they are laid end to end.
    let cams = cameras();
    let segs = lines(&cams, 13, 81);
    let mut p = Problem::new().unwrap();
    for (k, s) in segs.iter().enumerate() {
        let views: Vec<Vec<[f64; 2]>> = (0..3)
            .map(|v| {
                let n = 2 + (k + 2 * v) % 5;
                let (a, b) = ([s[4 * v], s[4 * v + 1]], [s[4 * v + 2], s[4 * v + 3]]);
                (0..n)
                    .map(|i| {
                        let t = i as f64 / (n - 1) as f64;
                        [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
                    })
                    .collect()
            })
            .collect();
        p.add_line_points([&views[0], &views[1], &views[2]])
            .unwrap();
    }
    assert_eq!(p.line_count(), 13);
    let sol = p.solve().unwrap();
    let t = tensor_from_cameras(&cams[0], &cams[1], &cams[2]).unwrap();
    let d = max_diff_up_to_sign(&sol.tensor, &t);
    assert!(d < 1e-8, "tensor differs from the cameras' by {d:e}");
}

#[test]
fn one_handle_per_thread() {
    // Problem is Send: handles built here are moved into threads and used there.
    fn assert_send<T: Send>() {}
    assert_send::<Problem>();
    let reference = demo_problem().solve().unwrap().tensor;
    let handles: Vec<_> = (0..4)
        .map(|_| {
            let mut p = demo_problem();
            std::thread::spawn(move || {
                let t = p.solve().unwrap().tensor;
                p.refine().unwrap();
                t
            })
        })
        .collect();
    for h in handles {
        let t = h.join().unwrap();
        for i in 0..27 {
            assert_eq!(t[i].to_bits(), reference[i].to_bits());
        }
    }
}

#[test]
fn raw_handle_is_usable_with_sys() {
    let mut p = demo_problem();
    p.solve().unwrap();
    let mut n = 0usize;
    // SAFETY: a live handle owned by p; not destroyed here.
    let rc = unsafe { trifocal::sys::tft_point_count(p.as_raw(), &mut n) };
    assert_eq!((rc, n), (trifocal::sys::TFT_OK, 30));
    assert!(format!("{p:?}").contains("points: 30"));
}
