//! The binding's tensor is bit-identical to the C CLI's
//! (`$TFT_CLI solve --no-refine FILE` prints %.17g, which round-trips).
//! Skipped, with a message, when TFT_CLI is not set.
mod common;

use common::*;
use std::path::{Path, PathBuf};
use std::process::Command;
use trifocal::Problem;

fn cli() -> Option<PathBuf> {
    std::env::var_os("TFT_CLI").map(PathBuf::from)
}

fn cli_json(cli: &Path, file: &Path) -> String {
    let out = Command::new(cli)
        .args(["solve", "--no-refine"])
        .arg(file)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", cli.display()));
    assert!(
        out.status.success(),
        "{} solve --no-refine {} failed: {}",
        cli.display(),
        file.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("CLI output is UTF-8")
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

fn compare(cli: &Path, file: &Path) {
    let json = cli_json(cli, file);
    let cli_t = json_numbers(&json, "tensor").expect("\"tensor\" in the CLI output");
    assert_eq!(cli_t.len(), 27, "CLI tensor has {} numbers", cli_t.len());
    let text = std::fs::read_to_string(file).unwrap();

    let mut p = Problem::new().unwrap();
    p.add_text(&text).unwrap();
    let sol = p.solve().unwrap();
    let name = file.display().to_string();
    assert_bits(&format!("{name}: tensor (text input)"), &sol.tensor, &cli_t);
    if let Some(lin) = json_numbers(&json, "tensor_linear") {
        assert_bits(&format!("{name}: tensor_linear"), &sol.tensor_linear, &lin);
    }
    if let Some(cams) = json_numbers(&json, "cameras") {
        let ours: Vec<f64> = sol.cameras.iter().flatten().copied().collect();
        assert_bits(&format!("{name}: cameras"), &ours, &cams);
    }

    let (pts, segs) = parse_text(&text);
    let mut q = Problem::new().unwrap();
    if !pts.is_empty() {
        q.add_points(&pts).unwrap();
    }
    if !segs.is_empty() {
        q.add_lines(&segs).unwrap();
    }
    let t = q.solve().unwrap().tensor;
    assert_bits(&format!("{name}: tensor (slice input)"), &t, &cli_t);
    eprintln!("bit-identical to the CLI: {name}");
}

#[test]
fn tensor_bit_identical_to_cli() {
    let Some(cli) = cli() else {
        eprintln!("skipped: TFT_CLI is not set (path of the tft executable)");
        return;
    };
    compare(&cli, &demo_scene());
    if let Some(dir) = vectors_dir() {
        for name in [
            "exact-7-points.txt",
            "noisy-20-points-10-lines.txt",
            "noisy-house.txt",
        ] {
            let f = dir.join(name);
            if f.exists() {
                compare(&cli, &f);
            }
        }
    }
    let cams = cameras();
    let file = std::env::temp_dir().join(format!("trifocal-rs-cli-{}.txt", std::process::id()));
    std::fs::write(&file, to_text(&points(&cams, 9, 21), &lines(&cams, 4, 22))).unwrap();
    compare(&cli, &file);
    let _ = std::fs::remove_file(&file);
}

#[test]
fn json_reader() {
    let j = r#"{"tensor_linear": [9, 9], "cameras": "recompute", "tensor": [1, -2.5e-3, 3],
               "cameras": [[1, 0], [2e2, 3]], "n": 4, "o": {"a": [5]}}"#;
    assert_eq!(json_numbers(j, "tensor").unwrap(), vec![1.0, -2.5e-3, 3.0]);
    assert_eq!(
        json_numbers(j, "cameras").unwrap(),
        vec![1.0, 0.0, 200.0, 3.0]
    );
    assert_eq!(json_numbers(j, "n").unwrap(), vec![4.0]);
    assert_eq!(json_numbers(j, "o").unwrap(), vec![5.0]);
    assert!(json_numbers(j, "missing").is_none());
}
