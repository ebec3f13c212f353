//! Exact data reproduces the tensor of the cameras that made it.
mod common;

use common::*;
use trifocal::{tensor_from_cameras, Problem, ResidualKind};

fn true_tensor(cams: &[[f64; 12]; 3]) -> [f64; 27] {
    tensor_from_cameras(&cams[0], &cams[1], &cams[2]).expect("tensor of the true cameras")
}

#[test]
fn seven_points_generated() {
    let cams = cameras();
    let pts = points(&cams, 7, 7);
    let mut p = Problem::new().unwrap();
    p.add_points(&pts).unwrap();
    let sol = p.solve().unwrap();
    let d = max_diff_up_to_sign(&sol.tensor, &true_tensor(&cams));
    assert!(d < 1e-9, "tensor differs from the cameras' by {d:e}");
    // fixed sign convention: the largest entry is positive, unit norm
    let big = sol
        .tensor
        .iter()
        .cloned()
        .fold(0.0f64, |m, v| if v.abs() > m.abs() { v } else { m });
    assert!(big > 0.0);
    let norm: f64 = sol.tensor.iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!((norm - 1.0).abs() < 1e-12);
    assert!(
        sol.residuals_linear.points_rms < 1e-6,
        "{:?}",
        sol.residuals_linear
    );
    assert_eq!(sol.residuals_linear.lines_rms, 0.0);
    assert_eq!(sol.points.len(), 7);
    assert!(sol.points_finite.iter().all(|&f| f));
}

#[test]
fn seven_points_from_vectors() {
    let Some(dir) = vectors_dir() else {
        eprintln!("skipped: TFT_VECTORS_DIR is not set (the generated-data test still ran)");
        return;
    };
    let text = std::fs::read_to_string(dir.join("exact-7-points.txt")).unwrap();
    let json = std::fs::read_to_string(dir.join("exact-7-points.expected.json")).unwrap();
    let flat = json_numbers(&json, "true_cameras").expect("true_cameras in the vector");
    assert_eq!(flat.len(), 36);
    let mut cams = [[0.0; 12]; 3];
    for v in 0..3 {
        cams[v].copy_from_slice(&flat[12 * v..12 * v + 12]);
    }
    let mut p = Problem::new().unwrap();
    p.add_text(&text).unwrap();
    assert_eq!(p.point_count(), 7);
    let sol = p.solve().unwrap();
    let d = max_diff_up_to_sign(&sol.tensor, &true_tensor(&cams));
    assert!(d < 1e-9, "tensor differs from the true cameras' by {d:e}");
    let expected = json_numbers(&json, "tensor").unwrap();
    let d = max_diff_up_to_sign(&sol.tensor, &expected);
    assert!(d < 1e-9, "tensor differs from the vector's by {d:e}");
    let expected_lin = json_numbers(&json, "tensor_linear").unwrap();
    let d = max_diff_up_to_sign(&sol.tensor_linear, &expected_lin);
    assert!(d < 1e-9, "linear tensor differs from the vector's by {d:e}");
}

#[test]
fn thirteen_lines_generated() {
    let cams = cameras();
    let segs = lines(&cams, 13, 13);
    let mut p = Problem::new().unwrap();
    p.add_lines(&segs).unwrap();
    let sol = p.solve().unwrap();
    let d = max_diff_up_to_sign(&sol.tensor, &true_tensor(&cams));
    assert!(d < 1e-8, "tensor differs from the cameras' by {d:e}");
    assert!(sol.residuals_linear.lines_rms < 1e-6);
    assert_eq!(sol.lines.len(), 13);
}

#[test]
fn mixed_points_and_lines_generated() {
    let cams = cameras();
    let pts = points(&cams, 3, 3);
    let segs = lines(&cams, 7, 77);
    let mut p = Problem::new().unwrap();
    p.add_points(&pts).unwrap();
    p.add_lines(&segs).unwrap();
    let sol = p.solve().unwrap();
    let d = max_diff_up_to_sign(&sol.tensor, &true_tensor(&cams));
    assert!(d < 1e-8, "tensor differs from the cameras' by {d:e}");
    // the cameras reproduce the tensor (P1 = [I | 0] frame)
    let t_cams = true_tensor(&sol.cameras);
    assert!(max_diff_up_to_sign(&t_cams, &sol.tensor) < 1e-9);
    assert_eq!(
        &sol.cameras[0],
        &[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0]
    );
}

#[test]
fn rows_flat_and_text_give_identical_bits() {
    let cams = cameras();
    let pts = points(&cams, 12, 5);
    let segs = lines(&cams, 4, 6);
    let flat_p: Vec<f64> = pts.iter().flatten().copied().collect();
    let flat_l: Vec<f64> = segs.iter().flatten().copied().collect();

    let mut a = Problem::new().unwrap();
    a.add_points(&pts).unwrap();
    a.add_lines(&segs).unwrap();
    let mut b = Problem::new().unwrap();
    b.add_points_flat(&flat_p).unwrap();
    b.add_lines_flat(&flat_l).unwrap();
    let mut c = Problem::new().unwrap();
    c.add_text(to_text(&pts, &segs)).unwrap();
    let mut d = Problem::new().unwrap();
    for r in &pts {
        d.add_point(r).unwrap();
    }
    for r in &segs {
        d.add_line(r).unwrap();
    }
    let ta = a.solve().unwrap().tensor;
    for (name, q) in [("flat", &mut b), ("text", &mut c), ("one by one", &mut d)] {
        let t = q.solve().unwrap().tensor;
        for i in 0..27 {
            assert_eq!(ta[i].to_bits(), t[i].to_bits(), "{name}: T[{i}]");
        }
    }
}

#[test]
fn refine_keeps_exact_solution() {
    let cams = cameras();
    let mut p = Problem::new().unwrap();
    p.add_points(&points(&cams, 10, 9)).unwrap();
    p.add_lines(&lines(&cams, 5, 10)).unwrap();
    p.solve().unwrap();
    let info = p.refine().unwrap();
    assert!(info.final_cost <= info.initial_cost + 1e-18);
    let r = p.residuals(ResidualKind::Refined).unwrap();
    assert!(r.points_rms < 1e-6 && r.lines_rms < 1e-6, "{r:?}");
    let sol = p.solution().unwrap();
    assert!(sol.refine_info.is_some());
    assert!(max_diff_up_to_sign(&sol.tensor, &true_tensor(&cams)) < 1e-8);
}
