//! Light systest: the declarations of this crate against include/trifocal.h.
//!
//! The header is parsed (path from TRIFOCAL_HEADER, else the project's
//! `include/trifocal.h` three levels above this crate): every enum value and
//! integer `#define` must equal the constant of the same name here, and every
//! `TFT_API` prototype must have the Rust signature listed below. The list is
//! tied to the `extern "C"` block at compile time (each entry coerces the
//! function to the listed pointer type, which also makes the linker resolve
//! every symbol), and to the header at run time.
use std::collections::BTreeMap;
use std::ffi::{c_char, c_int, c_uchar, c_uint, c_ulonglong, c_void, CStr};
use std::path::PathBuf;
use trifocal_sys::*;

fn header_path() -> PathBuf {
    match std::env::var_os("TRIFOCAL_HEADER") {
        Some(p) => PathBuf::from(p),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../include/trifocal.h"),
    }
}

fn header_text() -> String {
    let path = header_path();
    let raw = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "cannot read the C header {} ({}); set TRIFOCAL_HEADER to its path",
            path.display(),
            e
        )
    });
    strip_comments(&raw)
}

fn strip_comments(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = String::with_capacity(s.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'/' && i + 1 < b.len() && b[i + 1] == b'*' {
            let end = s[i + 2..].find("*/").map_or(b.len(), |k| i + 2 + k + 2);
            out.push(' ');
            i = end;
        } else if b[i] == b'/' && i + 1 < b.len() && b[i + 1] == b'/' {
            while i < b.len() && b[i] != b'\n' {
                i += 1;
            }
        } else if b[i] == b'"' {
            // copy a string literal verbatim
            let end = s[i + 1..].find('"').map_or(b.len(), |k| i + 1 + k + 1);
            out.push_str(&s[i..end]);
            i = end;
        } else {
            let ch = s[i..].chars().next().unwrap();
            out.push(ch);
            i += ch.len_utf8();
        }
    }
    out
}

fn parse_int(s: &str) -> Option<i64> {
    let s = s.trim();
    if let Some(h) = s.strip_prefix("0x").or_else(|| s.strip_prefix("0X")) {
        i64::from_str_radix(h, 16).ok()
    } else {
        s.parse().ok()
    }
}

/// Enum values and integer `#define`s named TFT_*.
fn header_constants(h: &str) -> (BTreeMap<String, i64>, BTreeMap<String, String>) {
    let mut ints = BTreeMap::new();
    let mut strings = BTreeMap::new();
    for line in h.lines() {
        let t = line.trim();
        if let Some(rest) = t.strip_prefix("#define") {
            let mut it = rest.split_whitespace();
            let (Some(name), Some(value)) = (it.next(), it.next()) else {
                continue;
            };
            if !name.starts_with("TFT_") {
                continue;
            }
            if let Some(v) = parse_int(value) {
                ints.insert(name.to_string(), v);
            } else if value.starts_with('"') {
                strings.insert(name.to_string(), value.trim_matches('"').to_string());
            }
        }
    }
    let mut rest = h;
    while let Some(k) = rest.find("typedef enum") {
        rest = &rest[k..];
        let open = rest.find('{').expect("enum without {");
        let close = rest.find('}').expect("enum without }");
        for item in rest[open + 1..close].split(',') {
            let item = item.trim();
            if item.is_empty() {
                continue;
            }
            let (name, value) = item
                .split_once('=')
                .unwrap_or_else(|| panic!("enum item without explicit value: {item}"));
            let v = parse_int(value).unwrap_or_else(|| panic!("bad enum value: {item}"));
            ints.insert(name.trim().to_string(), v);
        }
        rest = &rest[close..];
    }
    (ints, strings)
}

/// Names of the `typedef enum X {...} X;` types.
fn header_enum_types(h: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = h;
    while let Some(k) = rest.find("typedef enum") {
        rest = &rest[k + "typedef enum".len()..];
        let close = rest.find('}').unwrap();
        let semi = rest[close..].find(';').unwrap() + close;
        out.push(rest[close + 1..semi].trim().to_string());
        rest = &rest[semi..];
    }
    out
}

fn squash(s: &str) -> String {
    s.chars()
        .filter(|c| !c.is_whitespace())
        .collect::<String>()
        .replace(",)", ")")
}

/// Rust type of one C declaration such as `const double *const pts[3]`.
/// Returns (rust type, declared name).
fn rust_type_of(decl: &str, is_return: bool) -> (String, String) {
    let spaced = decl
        .replace('*', " * ")
        .replace('[', " [")
        .replace(']', "] ");
    let toks: Vec<&str> = spaced.split_whitespace().collect();
    let mut i = 0;
    let mut base_const = false;
    let mut base = String::new();
    while i < toks.len() && toks[i] != "*" {
        match toks[i] {
            "const" => base_const = true,
            "unsigned" if base.is_empty() => base = "unsigned".to_string(),
            "char" | "short" | "int" | "long" if base.starts_with("unsigned") => {
                base.push(' ');
                base.push_str(toks[i]);
            }
            "double" | "int" | "size_t" | "char" | "void" | "tft_problem" | "tft_alloc_fn"
                if base.is_empty() =>
            {
                base = toks[i].to_string()
            }
            _ => break, // the name
        }
        i += 1;
    }
    let mut ty = match base.as_str() {
        "double" => "f64",
        "int" => "c_int",
        "unsigned" | "unsigned int" => "c_uint",
        "unsigned char" => "c_uchar",
        "unsigned long long" => "c_ulonglong",
        "size_t" => "usize",
        "char" => "c_char",
        "void" => "c_void",
        "tft_problem" => "tft_problem",
        "tft_alloc_fn" => "tft_alloc_fn",
        other => panic!("unknown C type {other:?} in {decl:?}"),
    }
    .to_string();
    let mut pointee_const = base_const;
    let mut pointers = 0;
    while i < toks.len() && toks[i] == "*" {
        ty = format!("*{} {}", if pointee_const { "const" } else { "mut" }, ty);
        pointers += 1;
        i += 1;
        pointee_const = i < toks.len() && toks[i] == "const";
        if pointee_const {
            i += 1;
        }
    }
    let name = if i < toks.len() && !toks[i].starts_with('[') {
        i += 1;
        toks[i - 1].to_string()
    } else {
        String::new()
    };
    if i < toks.len() && toks[i].starts_with('[') {
        ty = format!("*{} {}", if pointee_const { "const" } else { "mut" }, ty);
        pointers += 1;
    }
    if is_return && base == "void" && pointers == 0 {
        ty = "()".to_string();
    }
    (ty, name)
}

/// `name -> "fn(args)->ret"` for every TFT_API prototype.
fn header_prototypes(h: &str) -> BTreeMap<String, String> {
    let code: String = h
        .lines()
        .filter(|l| !l.trim_start().starts_with('#'))
        .collect::<Vec<_>>()
        .join("\n");
    let mut out = BTreeMap::new();
    for stmt in code.split(';') {
        let Some(k) = stmt.find("TFT_API") else {
            continue;
        };
        let s = &stmt[k + "TFT_API".len()..];
        let open = s.find('(').expect("prototype without (");
        let close = s.rfind(')').expect("prototype without )");
        let (ret, name) = rust_type_of(&s[..open], true);
        let params = s[open + 1..close].trim();
        let mut args = Vec::new();
        if params != "void" {
            for p in params.split(',') {
                args.push(rust_type_of(p, false).0);
            }
        }
        let mut sig = format!("fn({})", args.join(","));
        if ret != "()" {
            sig.push_str("->");
            sig.push_str(&ret);
        }
        out.insert(name, squash(&sig));
    }
    out
}

/// The signature of the C typedef tft_alloc_fn as "fn(args)->ret".
fn header_alloc_fn(h: &str) -> String {
    let k = h.find("(*tft_alloc_fn)").expect("no tft_alloc_fn typedef");
    let start = h[..k].rfind("typedef").unwrap() + "typedef".len();
    let (ret, _) = rust_type_of(&format!("{} x", &h[start..k]), true);
    let rest = &h[k + "(*tft_alloc_fn)".len()..];
    let open = rest.find('(').unwrap();
    let close = rest.find(')').unwrap();
    let args: Vec<String> = rest[open + 1..close]
        .split(',')
        .map(|p| rust_type_of(p, false).0)
        .collect();
    squash(&format!("fn({})->{}", args.join(","), ret))
}

macro_rules! signatures {
    ($( $name:ident : fn( $($arg:ty),* ) $(-> $ret:ty)? ; )*) => {{
        let mut v: Vec<(&'static str, String)> = Vec::new();
        $(
            let f: unsafe extern "C" fn($($arg),*) $(-> $ret)? = $name;
            assert!(f as usize != 0);
            v.push((
                stringify!($name),
                squash(concat!("fn(", $(stringify!($arg), ",",)* ")" $(, "->", stringify!($ret))?)),
            ));
        )*
        v
    }};
}

fn rust_signatures() -> Vec<(&'static str, String)> {
    signatures! {
        tft_version: fn() -> *const c_char;
        tft_version_number: fn() -> c_int;
        tft_abi_version: fn() -> c_int;
        tft_strerror: fn(c_int) -> *const c_char;
        tft_problem_create: fn(*mut *mut tft_problem) -> c_int;
        tft_problem_create_with: fn(tft_alloc_fn, *mut c_void, *mut *mut tft_problem) -> c_int;
        tft_problem_destroy: fn(*mut tft_problem);
        tft_problem_clear: fn(*mut tft_problem) -> c_int;
        tft_errmsg: fn(*const tft_problem) -> *const c_char;
        tft_add_point: fn(*mut tft_problem, *const f64) -> c_int;
        tft_add_points: fn(*mut tft_problem, *const f64, usize) -> c_int;
        tft_add_line: fn(*mut tft_problem, *const f64) -> c_int;
        tft_add_lines: fn(*mut tft_problem, *const f64, usize) -> c_int;
        tft_add_line_points: fn(*mut tft_problem, *const *const f64, *const usize) -> c_int;
        tft_add_text: fn(*mut tft_problem, *const c_char, usize, *mut usize) -> c_int;
        tft_point_count: fn(*const tft_problem, *mut usize) -> c_int;
        tft_line_count: fn(*const tft_problem, *mut usize) -> c_int;
        tft_set_option: fn(*mut tft_problem, c_int, f64) -> c_int;
        tft_get_option: fn(*const tft_problem, c_int, *mut f64) -> c_int;
        tft_solve: fn(*mut tft_problem) -> c_int;
        tft_refine: fn(*mut tft_problem) -> c_int;
        tft_get_refine_info: fn(*const tft_problem, c_int, *mut f64) -> c_int;
        tft_set_cameras: fn(*mut tft_problem, *const f64) -> c_int;
        tft_set_points_h: fn(*mut tft_problem, *const f64) -> c_int;
        tft_set_lines_h: fn(*mut tft_problem, *const f64) -> c_int;
        tft_get_tensor: fn(*const tft_problem, *mut f64) -> c_int;
        tft_get_tensor_linear: fn(*const tft_problem, *mut f64) -> c_int;
        tft_get_singular_values: fn(*const tft_problem, *mut f64) -> c_int;
        tft_get_cameras: fn(*const tft_problem, *mut f64) -> c_int;
        tft_get_epipoles: fn(*const tft_problem, *mut f64, *mut f64) -> c_int;
        tft_get_fundamental: fn(*const tft_problem, *mut f64, *mut f64) -> c_int;
        tft_get_points: fn(*const tft_problem, *mut f64, *mut c_int) -> c_int;
        tft_get_points_h: fn(*const tft_problem, *mut f64) -> c_int;
        tft_get_lines: fn(*const tft_problem, *mut f64) -> c_int;
        tft_get_lines_h: fn(*const tft_problem, *mut f64) -> c_int;
        tft_get_residuals: fn(*const tft_problem, c_int, *mut f64, *mut f64) -> c_int;
        tft_get_feature_residuals: fn(*const tft_problem, *mut f64, *mut f64) -> c_int;
        tft_get_diagnostic: fn(*const tft_problem, c_int, *mut f64) -> c_int;
        tft_solve_robust: fn(*mut tft_problem, f64, f64, c_ulonglong) -> c_int;
        tft_get_inliers: fn(*const tft_problem, *mut c_uchar) -> c_int;
        tft_get_robust_info: fn(*const tft_problem, c_int, *mut f64) -> c_int;
        tft_workspace_size: fn(usize, usize, c_uint, *mut usize) -> c_int;
        tft_problem_create_in: fn(*mut c_void, usize, *mut *mut tft_problem) -> c_int;
        tft_tensor_from_cameras: fn(*const f64, *const f64, *const f64, *mut f64) -> c_int;
        tft_transfer_point: fn(*const f64, *const f64, *const f64, *mut f64) -> c_int;
        tft_transfer_line: fn(*const f64, *const f64, *const f64, *mut f64) -> c_int;
        tft_tensor_transform: fn(*const f64, *const f64, *const f64, *const f64, *mut f64) -> c_int;
        tft_epipoles_from_tensor: fn(*const f64, *mut f64, *mut f64) -> c_int;
        tft_fundamental_from_tensor: fn(*const f64, *mut f64, *mut f64) -> c_int;
    }
}

macro_rules! constants {
    ($($c:ident),* $(,)?) => {
        vec![$((stringify!($c), $c as i64)),*]
    };
}

fn rust_constants() -> Vec<(&'static str, i64)> {
    constants![
        TFT_VERSION_MAJOR,
        TFT_VERSION_MINOR,
        TFT_VERSION_PATCH,
        TFT_VERSION_NUMBER,
        TFT_ABI_VERSION,
        TFT_OK,
        TFT_ERR_INVALID_ARGUMENT,
        TFT_ERR_NONFINITE,
        TFT_ERR_ZERO_LENGTH,
        TFT_ERR_TOO_FEW,
        TFT_ERR_COINCIDENT,
        TFT_ERR_COLLINEAR,
        TFT_ERR_DEGENERATE,
        TFT_ERR_NO_CONVERGENCE,
        TFT_ERR_NOMEM,
        TFT_ERR_LAPACK,
        TFT_ERR_MISUSE,
        TFT_ERR_NOT_SOLVED,
        TFT_ERR_PARSE,
        TFT_ERR_PLANAR,
        TFT_ERR_CONCURRENT,
        TFT_ERR_COINCIDENT_CENTRES,
        TFT_ERR_BAD_THRESHOLD,
        TFT_ERR_BAD_CONFIDENCE,
        TFT_ERR_NO_GOOD_SAMPLE,
        TFT_OPT_EQUATIONS_PER_POINT,
        TFT_OPT_CAMERA_METHOD,
        TFT_OPT_LINE_REWEIGHT,
        TFT_OPT_TRIANGULATION_ITERATIONS,
        TFT_OPT_MAX_ITERATIONS,
        TFT_OPT_FUNCTION_TOLERANCE,
        TFT_OPT_PARAMETER_TOLERANCE,
        TFT_OPT_GRADIENT_TOLERANCE,
        TFT_OPT_INITIAL_DAMPING,
        TFT_OPT_LOSS,
        TFT_OPT_LOSS_SCALE,
        TFT_OPT_RANSAC_MAX_SAMPLES,
        TFT_OPT_RANSAC_SAMPLER,
        TFT_OPT_RANSAC_LOCAL_ROUNDS,
        TFT_OPT_EPIPOLES,
        TFT_OPT_POINT_REWEIGHT,
        TFT_SAMPLER_LINEAR,
        TFT_SAMPLER_SIX_POINT,
        TFT_SAMPLER_AUTO,
        TFT_EPIPOLES_PAPER,
        TFT_EPIPOLES_ALGEBRAIC,
        TFT_LOSS_NONE,
        TFT_LOSS_HUBER,
        TFT_LOSS_CAUCHY,
        TFT_CAMERAS_RECOMPUTE,
        TFT_CAMERAS_CLOSED_FORM,
        TFT_CAMERAS_DIRECT,
        TFT_TERM_CONVERGENCE,
        TFT_TERM_NO_CONVERGENCE,
        TFT_TERM_FAILURE,
        TFT_INFO_ITERATIONS,
        TFT_INFO_SUCCESSFUL_STEPS,
        TFT_INFO_UNSUCCESSFUL_STEPS,
        TFT_INFO_INITIAL_COST,
        TFT_INFO_FINAL_COST,
        TFT_INFO_TERMINATION,
        TFT_INFO_COST_EVALUATIONS,
        TFT_INFO_JACOBIAN_EVALUATIONS,
        TFT_RESIDUALS_LINEAR,
        TFT_RESIDUALS_REFINED,
        TFT_DIAG_NULL_GAP,
        TFT_DIAG_SV_RATIO,
        TFT_DIAG_HOMOGRAPHY_12,
        TFT_DIAG_HOMOGRAPHY_13,
        TFT_DIAG_HOMOGRAPHY_23,
        TFT_DIAG_LINE_CONCURRENCY,
        TFT_DIAG_IMAGE_COLLINEARITY,
        TFT_RINFO_SAMPLES,
        TFT_RINFO_DEGENERATE_SAMPLES,
        TFT_RINFO_MODELS,
        TFT_RINFO_INLIER_POINTS,
        TFT_RINFO_INLIER_LINES,
        TFT_RINFO_SCORE,
        TFT_RINFO_REQUIRED_SAMPLES,
        TFT_WORK_SOLVE,
        TFT_WORK_REFINE,
        TFT_WORK_ROBUST,
    ]
}

#[test]
fn constants_match_header() {
    let (ints, strings) = header_constants(&header_text());
    let rust: BTreeMap<String, i64> = rust_constants()
        .into_iter()
        .map(|(n, v)| (n.to_string(), v))
        .collect();
    assert!(
        ints.len() > 40,
        "parsed only {} constants from the header",
        ints.len()
    );
    for (name, v) in &ints {
        match rust.get(name) {
            Some(r) => assert_eq!(r, v, "{name}: Rust {r}, header {v}"),
            None => panic!("header constant {name} = {v} is missing from trifocal-sys"),
        }
    }
    for name in rust.keys() {
        assert!(
            ints.contains_key(name),
            "{name} is in trifocal-sys but not in the header"
        );
    }
    assert_eq!(
        strings.get("TFT_VERSION_STRING").map(String::as_str),
        Some(TFT_VERSION_STRING)
    );
}

#[test]
fn enum_types_declared() {
    // Each header enum type has a Rust alias (checked by compiling this list).
    let declared: [(&str, c_int); 12] = [
        ("tft_status", 0 as tft_status),
        ("tft_option", 0 as tft_option),
        ("tft_loss", 0 as tft_loss),
        ("tft_camera_method", 0 as tft_camera_method),
        ("tft_termination", 0 as tft_termination),
        ("tft_info", 0 as tft_info),
        ("tft_residual_kind", 0 as tft_residual_kind),
        ("tft_sampler", 0 as tft_sampler),
        ("tft_epipole_method", 0 as tft_epipole_method),
        ("tft_diagnostic", 0 as tft_diagnostic),
        ("tft_robust_info", 0 as tft_robust_info),
        ("tft_work_flags", 0 as tft_work_flags),
    ];
    let mut from_header = header_enum_types(&header_text());
    from_header.sort();
    let mut ours: Vec<String> = declared.iter().map(|d| d.0.to_string()).collect();
    ours.sort();
    assert_eq!(from_header, ours);
}

#[test]
fn signatures_match_header() {
    let h = header_text();
    let header = header_prototypes(&h);
    let rust: BTreeMap<String, String> = rust_signatures()
        .into_iter()
        .map(|(n, s)| (n.to_string(), s))
        .collect();
    assert!(
        header.len() >= 40,
        "parsed only {} prototypes",
        header.len()
    );
    let mut problems = Vec::new();
    for (name, sig) in &header {
        match rust.get(name) {
            Some(r) if r == sig => {}
            Some(r) => problems.push(format!("{name}: header {sig}, Rust {r}")),
            None => problems.push(format!("{name}: in the header, not in trifocal-sys")),
        }
    }
    for name in rust.keys() {
        if !header.contains_key(name) {
            problems.push(format!("{name}: in trifocal-sys, not in the header"));
        }
    }
    assert!(
        problems.is_empty(),
        "signature mismatches:\n{}",
        problems.join("\n")
    );

    // the allocation hook typedef
    let alloc: tft_alloc_fn =
        None::<unsafe extern "C" fn(*mut c_void, *mut c_void, usize, usize) -> *mut c_void>;
    assert!(alloc.is_none());
    assert_eq!(
        header_alloc_fn(&h),
        squash("fn(*mut c_void,*mut c_void,usize,usize)->*mut c_void")
    );
}

#[test]
fn linked_library_matches_header() {
    unsafe {
        assert_eq!(
            tft_abi_version(),
            TFT_ABI_VERSION,
            "ABI major of the linked library"
        );
        assert_eq!(tft_version_number(), TFT_VERSION_NUMBER);
        let v = CStr::from_ptr(tft_version()).to_str().unwrap();
        assert_eq!(v, TFT_VERSION_STRING);
    }
}

#[test]
fn raw_calls_on_null_do_not_crash() {
    unsafe {
        assert!(!tft_errmsg(std::ptr::null()).is_null());
        assert_eq!(tft_solve(std::ptr::null_mut()), TFT_ERR_INVALID_ARGUMENT);
        assert_eq!(
            tft_problem_create(std::ptr::null_mut()),
            TFT_ERR_INVALID_ARGUMENT
        );
        tft_problem_destroy(std::ptr::null_mut());
        let unknown = CStr::from_ptr(tft_strerror(999)).to_str().unwrap();
        assert!(!unknown.is_empty());
        for code in TFT_OK..=TFT_ERR_NO_GOOD_SAMPLE {
            let text = CStr::from_ptr(tft_strerror(code)).to_str().unwrap();
            assert_ne!(text, unknown, "code {code} has no text");
        }
        assert_eq!(
            tft_problem_create_in(std::ptr::null_mut(), 0, std::ptr::null_mut()),
            TFT_ERR_INVALID_ARGUMENT
        );
        assert_eq!(
            tft_workspace_size(1, 1, 0, std::ptr::null_mut()),
            TFT_ERR_INVALID_ARGUMENT
        );
    }
}

#[test]
fn raw_round_trip() {
    // The 7-point minimum through the raw API: create, add, solve, read, destroy.
    let cams = [
        [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        [
            900.0, 20.0, 300.0, -250.0, -5.0, 880.0, 220.0, 40.0, 0.05, 0.1, 1.0, -0.3,
        ],
        [
            800.0, -15.0, 400.0, 300.0, 30.0, 830.0, 260.0, -120.0, -0.1, 0.05, 1.0, 0.4,
        ],
    ];
    let pts3 = [
        [0.1, 0.2, 4.0],
        [-0.5, 0.3, 5.0],
        [0.7, -0.4, 6.0],
        [0.2, 0.9, 4.5],
        [-0.8, -0.6, 5.5],
        [0.4, 0.1, 7.0],
        [-0.3, 0.5, 3.5],
    ];
    let mut xy = Vec::new();
    for x in &pts3 {
        for p in &cams {
            let h = [
                p[0] * x[0] + p[1] * x[1] + p[2] * x[2] + p[3],
                p[4] * x[0] + p[5] * x[1] + p[6] * x[2] + p[7],
                p[8] * x[0] + p[9] * x[1] + p[10] * x[2] + p[11],
            ];
            xy.push(h[0] / h[2]);
            xy.push(h[1] / h[2]);
        }
    }
    unsafe {
        let mut p: *mut tft_problem = std::ptr::null_mut();
        assert_eq!(tft_problem_create(&mut p), TFT_OK);
        assert!(!p.is_null());
        assert_eq!(tft_add_points(p, xy.as_ptr(), 7), TFT_OK);
        let mut n = 0usize;
        assert_eq!(tft_point_count(p, &mut n), TFT_OK);
        assert_eq!(n, 7);
        assert_eq!(tft_solve(p), TFT_OK);
        let mut t = [0.0f64; 27];
        let mut t_true = [0.0f64; 27];
        assert_eq!(tft_get_tensor(p, t.as_mut_ptr()), TFT_OK);
        assert_eq!(
            tft_tensor_from_cameras(
                cams[0].as_ptr(),
                cams[1].as_ptr(),
                cams[2].as_ptr(),
                t_true.as_mut_ptr()
            ),
            TFT_OK
        );
        for i in 0..27 {
            assert!(
                (t[i] - t_true[i]).abs() < 1e-9,
                "T[{i}] {} vs {}",
                t[i],
                t_true[i]
            );
        }
        tft_problem_destroy(p);
    }
}
