//! Every error path gives an Err of the right variant, never a crash, and
//! leaves the problem usable.
mod common;

use common::*;
use std::alloc::{alloc, dealloc, realloc, Layout};
use std::ffi::c_void;
use std::sync::atomic::{AtomicIsize, Ordering};
use trifocal::{
    epipoles_from_tensor, tensor_from_cameras, transfer_point, CameraMethod, EpipoleMethod, Error,
    Loss, OptionKey, Problem, ResidualKind, Sampler, Setting,
};

fn problem_with(n_points: usize) -> Problem {
    let mut p = Problem::new().unwrap();
    if n_points > 0 {
        p.add_points(&points(&cameras(), n_points, 42)).unwrap();
    }
    p
}

#[test]
fn too_few_correspondences() {
    let mut p = problem_with(6);
    let e = p.solve().unwrap_err();
    assert!(matches!(e, Error::TooFew(_)), "{e:?}");
    assert_eq!(e.code(), trifocal::sys::TFT_ERR_TOO_FEW);
    assert!(e.to_string().contains("too few"), "{e}");
    // 6 points + 1 line: 2 + 24 = 26 is enough
    p.add_lines(&lines(&cameras(), 1, 1)).unwrap();
    p.solve().unwrap();
    // empty problem
    let mut q = Problem::new().unwrap();
    assert!(matches!(q.solve(), Err(Error::TooFew(_))));
}

#[test]
fn nan_and_inf_are_rejected_all_or_nothing() {
    let mut p = problem_with(0);
    let mut pts = points(&cameras(), 8, 1);
    pts[5][3] = f64::NAN;
    let e = p.add_points(&pts).unwrap_err();
    assert!(matches!(e, Error::NonFinite(_)), "{e:?}");
    assert!(e.message().contains("point 5"), "{e}");
    assert_eq!(p.point_count(), 0, "nothing added on error");

    let mut flat = vec![1.0; 12];
    flat[7] = f64::INFINITY;
    assert!(matches!(p.add_points_flat(&flat), Err(Error::NonFinite(_))));
    assert!(matches!(
        p.add_point(&[1.0, 2.0, 3.0, f64::NAN, 5.0, 6.0]),
        Err(Error::NonFinite(_))
    ));

    let mut segs = lines(&cameras(), 2, 2);
    segs[1][0] = f64::NAN;
    assert!(matches!(p.add_lines(&segs), Err(Error::NonFinite(_))));
    assert_eq!(p.line_count(), 0);

    let nan_cam = [f64::NAN; 12];
    let c = cameras();
    assert!(matches!(
        tensor_from_cameras(&nan_cam, &c[1], &c[2]),
        Err(Error::NonFinite(_))
    ));
    let t = tensor_from_cameras(&c[0], &c[1], &c[2]).unwrap();
    assert!(matches!(
        transfer_point(&t, &[f64::NAN, 0.0], &[0.0, 0.0]),
        Err(Error::NonFinite(_))
    ));
    let mut tn = t;
    tn[3] = f64::NAN;
    assert!(matches!(
        epipoles_from_tensor(&tn),
        Err(Error::NonFinite(_))
    ));

    // still usable
    p.add_points(&points(&cameras(), 7, 3)).unwrap();
    p.solve().unwrap();
}

#[test]
fn coordinates_beyond_1e100_are_out_of_range() {
    let mut p = problem_with(0);
    let mut pts = points(&cameras(), 8, 1);
    pts[6][2] = -2e100;
    let e = p.add_points(&pts).unwrap_err();
    assert!(matches!(e, Error::OutOfRange(_)), "{e:?}");
    assert!(e.message().starts_with(trifocal::strerror(e.code())), "{e}");
    assert!(matches!(e.family(), Error::InvalidArgument(_)));
    assert_eq!(p.point_count(), 0, "nothing added on error");
    let mut segs = lines(&cameras(), 2, 2);
    segs[1][9] = 1e101;
    assert!(matches!(p.add_lines(&segs), Err(Error::OutOfRange(_))));
    let ok: Vec<[f64; 2]> = vec![[0.0, 0.0], [1.0, 1.0]];
    let far: Vec<[f64; 2]> = vec![[0.0, 0.0], [1e101, 1.0]];
    assert!(matches!(
        p.add_line_points([&ok, &ok, &far]),
        Err(Error::OutOfRange(_))
    ));
    assert_eq!(p.line_count(), 0);
    // 1e100 itself is still in range
    p.add_point(&[1e100, 0.0, 1.0, 2.0, 3.0, 4.0]).unwrap();
}

#[test]
fn zero_length_segment() {
    let mut p = problem_with(0);
    let mut segs = lines(&cameras(), 3, 4);
    segs[2][4] = segs[2][6];
    segs[2][5] = segs[2][7];
    let e = p.add_lines(&segs).unwrap_err();
    assert!(matches!(e, Error::ZeroLength(_)), "{e:?}");
    assert!(e.message().contains("line 2"), "{e}");
    assert_eq!(p.line_count(), 0);
    let e = p.add_text("l 1 1 2 2  3 3 3 3  5 5 6 6\n").unwrap_err();
    assert!(matches!(e, Error::ZeroLength(_)), "{e:?}");
    // many points on a line, all equal in view 2
    let ok: Vec<[f64; 2]> = vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]];
    let same: Vec<[f64; 2]> = vec![[4.0, 4.0]; 3];
    assert!(matches!(
        p.add_line_points([&ok, &same, &ok]),
        Err(Error::ZeroLength(_))
    ));
    assert!(matches!(
        p.add_line_points([&ok, &ok[..1], &ok]),
        Err(Error::InvalidArgument(_))
    ));
    p.add_line_points([&ok, &ok, &ok]).unwrap();
    assert_eq!(p.line_count(), 1);
}

#[test]
fn bad_text_lines() {
    let mut p = problem_with(0);
    let good = to_text(&points(&cameras(), 3, 8), &[]);
    for (bad, line) in [
        ("p 1 2 3\n", 1usize),               // too few numbers
        ("p 1 2 3 4 5 6 7\n", 1),            // trailing token
        ("# comment\n\nq 1 2 3 4 5 6\n", 3), // unknown record
        ("p 1 2 3 4 5 six\n", 1),            // not a number
        ("l 1 2 3 4 5 6 7 8 9 10 11\n", 1),  // 11 numbers
    ] {
        let text = format!("{good}{bad}");
        let e = p.add_text(&text).unwrap_err();
        assert!(matches!(e, Error::Parse(_)), "{bad:?}: {e:?}");
        let want = format!("(line {})", line + 4); // good has a comment + 3 points
        assert!(e.message().ends_with(&want), "{bad:?}: {e} (want {want})");
        assert_eq!(p.point_count(), 0, "all or nothing");
    }
    // numbers are plain decimals: nan, inf, hex and overflow are not
    for bad in ["nan", "inf", "0x1p3", "1e400"] {
        let e = p.add_text(format!("p 1 2 3 4 {bad} 6\n")).unwrap_err();
        assert!(matches!(e, Error::Parse(_)), "{bad}: {e:?}");
        assert!(e.message().ends_with("(line 1)"), "{e}");
    }
    // a decimal beyond 1e100 pixels is a value error, with its line
    let e = p
        .add_text(format!("{good}p 1 2 3 4 1e101 6\n"))
        .unwrap_err();
    assert!(matches!(e, Error::OutOfRange(_)), "{e:?}");
    assert!(e.message().ends_with("(line 5)"), "{e}");
    // bytes that are not UTF-8 are just a parse error
    assert!(matches!(
        p.add_text(&b"p 1 2 \xff\xfe\n"[..]),
        Err(Error::Parse(_))
    ));
    p.add_text(&good).unwrap();
    p.add_text("").unwrap();
    assert_eq!(p.point_count(), 3);
}

#[test]
fn results_before_solve() {
    let mut p = problem_with(8);
    assert!(matches!(p.tensor(), Err(Error::NotSolved(_))));
    assert!(matches!(p.tensor_linear(), Err(Error::NotSolved(_))));
    assert!(matches!(p.singular_values(), Err(Error::NotSolved(_))));
    assert!(matches!(p.cameras(), Err(Error::NotSolved(_))));
    assert!(matches!(p.epipoles(), Err(Error::NotSolved(_))));
    assert!(matches!(p.fundamental(), Err(Error::NotSolved(_))));
    assert!(matches!(p.points(), Err(Error::NotSolved(_))));
    assert!(matches!(p.points_h(), Err(Error::NotSolved(_))));
    assert!(matches!(p.lines(), Err(Error::NotSolved(_))));
    assert!(matches!(p.lines_h(), Err(Error::NotSolved(_))));
    assert!(matches!(
        p.residuals(ResidualKind::Linear),
        Err(Error::NotSolved(_))
    ));
    assert!(matches!(p.feature_residuals(), Err(Error::NotSolved(_))));
    assert!(matches!(p.solution(), Err(Error::NotSolved(_))));
    assert!(matches!(p.refine(), Err(Error::NotSolved(_))));
    assert!(matches!(p.refine_info(), Err(Error::NotSolved(_))));
    assert!(matches!(
        p.set_points_h(&[[0.0, 0.0, 1.0, 1.0]; 8]),
        Err(Error::NotSolved(_))
    ));
    let e = p.tensor().unwrap_err();
    assert!(e.to_string().contains("tft_solve"), "{e}");

    p.solve().unwrap();
    p.tensor().unwrap();
    // refined residuals and the report need a refinement
    assert!(matches!(
        p.residuals(ResidualKind::Refined),
        Err(Error::NotSolved(_))
    ));
    assert!(matches!(p.refine_info(), Err(Error::NotSolved(_))));
    p.refine().unwrap();
    p.refine_info().unwrap();
    // new input discards the results
    p.add_points(&points(&cameras(), 1, 99)).unwrap();
    assert!(matches!(p.tensor(), Err(Error::NotSolved(_))));
    p.clear().unwrap();
    assert_eq!(p.point_count(), 0);
}

#[test]
fn bad_option_values() {
    let mut p = problem_with(0);
    let cases = [
        Setting::EquationsPerPoint(5),
        Setting::EquationsPerPoint(0),
        Setting::FunctionTolerance(-1.0),
        Setting::LossScale(0.0),
        Setting::MaxIterations(2_000_000),
        Setting::LineReweight(101),
        Setting::TriangulationIterations(1001),
        Setting::RansacMaxSamples(0),
        Setting::RansacLocalRounds(101),
        Setting::PointReweight(1_000_000),
    ];
    for s in cases {
        let before = p.option(s.key()).unwrap();
        let e = p.set_option(s).unwrap_err();
        assert!(matches!(e, Error::InvalidArgument(_)), "{s:?}: {e:?}");
        assert_eq!(
            p.option(s.key()).unwrap(),
            before,
            "{s:?}: the option keeps its value"
        );
    }
    for s in [
        Setting::LossScale(f64::NAN),
        Setting::InitialDamping(f64::INFINITY),
    ] {
        assert!(matches!(p.set_option(s), Err(Error::NonFinite(_))), "{s:?}");
    }
    assert!(matches!(
        p.set_option_raw(999, 1.0),
        Err(Error::InvalidArgument(_))
    ));
    assert!(matches!(
        p.set_option_raw(1, 4.5),
        Err(Error::InvalidArgument(_))
    ));
    // good values round-trip
    let good = [
        Setting::EquationsPerPoint(4),
        Setting::CameraMethod(CameraMethod::ClosedForm),
        Setting::LineReweight(2),
        Setting::TriangulationIterations(5),
        Setting::MaxIterations(50),
        Setting::FunctionTolerance(1e-10),
        Setting::ParameterTolerance(1e-10),
        Setting::GradientTolerance(1e-12),
        Setting::InitialDamping(1e-3),
        Setting::Loss(Loss::Huber),
        Setting::LossScale(2.0),
        Setting::RansacMaxSamples(500),
        Setting::RansacSampler(Sampler::SixPoint),
        Setting::RansacLocalRounds(0),
        Setting::Epipoles(EpipoleMethod::Paper),
        Setting::PointReweight(3),
    ];
    for s in good {
        p.set_option(s).unwrap();
        assert_eq!(p.option(s.key()).unwrap(), s.value(), "{s:?}");
    }
    assert_eq!(p.option(OptionKey::EquationsPerPoint).unwrap(), 4.0);
}

#[test]
fn wrong_shapes_from_rust() {
    let mut p = problem_with(0);
    for len in [1usize, 5, 7, 13] {
        let e = p.add_points_flat(&vec![1.0; len]).unwrap_err();
        assert!(matches!(e, Error::InvalidArgument(_)), "{len}: {e:?}");
        assert!(e.message().contains(&len.to_string()), "{e}");
    }
    for len in [1usize, 11, 13, 25] {
        assert!(matches!(
            p.add_lines_flat(&vec![1.0; len]),
            Err(Error::InvalidArgument(_))
        ));
    }
    // empty input adds nothing (NULL with count 0 is a no-op)
    p.add_points(&[]).unwrap();
    p.add_points_flat(&[]).unwrap();
    p.add_lines(&[]).unwrap();
    p.add_lines_flat(&[]).unwrap();
    p.add_text("").unwrap();
    assert_eq!(p.point_count() + p.line_count(), 0);

    let mut q = problem_with(9);
    q.solve().unwrap();
    assert!(matches!(
        q.set_cameras_flat(&[0.0; 35]),
        Err(Error::InvalidArgument(_))
    ));
    assert!(matches!(
        q.set_points_h(&[[0.0, 0.0, 1.0, 1.0]; 8]),
        Err(Error::InvalidArgument(_))
    ));
    assert!(matches!(
        q.set_points_h(&[[0.0, 0.0, 1.0, 1.0]; 10]),
        Err(Error::InvalidArgument(_))
    ));
    assert!(matches!(
        q.set_lines_h(&[[1.0; 8]; 1]),
        Err(Error::InvalidArgument(_))
    ));
    // a zero homogeneous vector is an invalid value
    let mut xh = q.points_h().unwrap();
    xh[3] = [0.0; 4];
    assert!(matches!(
        q.set_points_h(&xh),
        Err(Error::InvalidArgument(_))
    ));
}

#[test]
fn degenerate_configurations() {
    let mut p = problem_with(0);
    p.add_points(&vec![[10.0, 20.0, 30.0, 40.0, 50.0, 60.0]; 8])
        .unwrap();
    assert!(
        matches!(p.solve(), Err(Error::Coincident(_))),
        "{:?}",
        p.solve()
    );

    let mut q = problem_with(0);
    let rows: Vec<[f64; 6]> = (0..8)
        .map(|i| {
            let t = i as f64;
            [t, 2.0 * t + 1.0, 3.0 * t * t, t, 5.0 + t, t * t * t]
        })
        .collect();
    q.add_points(&rows).unwrap();
    assert!(
        matches!(q.solve(), Err(Error::Collinear(_))),
        "{:?}",
        q.solve()
    );

    // singular P1 for set_cameras
    let mut r = problem_with(7);
    let c = cameras();
    let bad = [[0.0; 12], c[1], c[2]];
    assert!(matches!(r.set_cameras(&bad), Err(Error::Degenerate(_))));
    assert!(matches!(
        tensor_from_cameras(&[0.0; 12], &c[1], &c[2]),
        Err(Error::Degenerate(_))
    ));
    // no correspondences for set_cameras
    let mut s = problem_with(0);
    assert!(matches!(s.set_cameras(&c), Err(Error::TooFew(_))));
}

#[test]
fn error_trait_and_codes() {
    fn takes_std_error(_: &dyn std::error::Error) {}
    let e = Error::from_code(trifocal::sys::TFT_ERR_PARSE, "x");
    takes_std_error(&e);
    assert!(matches!(e, Error::Parse(_)));
    // every code the library has a text for has its variant
    let unknown = trifocal::strerror(-1);
    let last = (1..).find(|&c| trifocal::strerror(c) == unknown).unwrap() - 1;
    assert_eq!(last, trifocal::sys::TFT_ERR_UNSUPPORTED);
    for code in 1..=last {
        let e = Error::from_code(code, trifocal::strerror(code));
        assert_eq!(e.code(), code);
        assert_eq!(e.to_string(), trifocal::strerror(code));
        assert!(!matches!(e, Error::Unknown(..)));
    }
    assert!(matches!(Error::from_code(77, "?"), Error::Unknown(77, _)));
}

#[test]
fn error_families() {
    use trifocal::sys;
    // The families the header documents for tft_status_base.
    let degenerate = [
        sys::TFT_ERR_PLANAR,
        sys::TFT_ERR_CONCURRENT,
        sys::TFT_ERR_COINCIDENT_CENTRES,
        sys::TFT_ERR_NO_GOOD_SAMPLE,
    ];
    let invalid = [
        sys::TFT_ERR_BAD_THRESHOLD,
        sys::TFT_ERR_BAD_CONFIDENCE,
        sys::TFT_ERR_OUT_OF_RANGE,
    ];
    for code in 1..=sys::TFT_ERR_UNSUPPORTED {
        let e = Error::from_code(code, "message");
        let want = if degenerate.contains(&code) {
            sys::TFT_ERR_DEGENERATE
        } else if invalid.contains(&code) {
            sys::TFT_ERR_INVALID_ARGUMENT
        } else {
            code
        };
        assert_eq!(e.base_code(), want, "{e:?}");
        let f = e.family();
        assert_eq!((f.code(), f.message()), (want, "message"), "{e:?}");
        assert_eq!(f.family(), f, "a family is its own family");
        assert_eq!(e.is_degenerate(), want == sys::TFT_ERR_DEGENERATE, "{e:?}");
    }
    assert!(matches!(
        Error::Planar("m".into()).family(),
        Error::Degenerate(m) if m == "m"
    ));
    assert!(matches!(
        Error::OutOfRange("m".into()).family(),
        Error::InvalidArgument(_)
    ));
    // AtInfinity is its own family (tft_status_base(21) == 21)
    let e = Error::from_code(sys::TFT_ERR_AT_INFINITY, "m");
    assert!(matches!(e, Error::AtInfinity(ref m) if m == "m"), "{e:?}");
    assert_eq!(
        (e.base_code(), e.family()),
        (sys::TFT_ERR_AT_INFINITY, e.clone())
    );
    // a code this crate does not know is its own family
    assert_eq!(
        Error::from_code(77, "?").family(),
        Error::Unknown(77, "?".into())
    );
    // `?` converts into Box<dyn Error>
    fn boxed() -> Result<(), Box<dyn std::error::Error>> {
        let mut p = Problem::new()?;
        p.solve()?;
        Ok(())
    }
    assert!(boxed().unwrap_err().to_string().contains("too few"));
}

/// A realloc-style hook over std::alloc that refuses allocations once its
/// budget is spent and counts live bytes (a leak check).
struct Budget {
    left: AtomicIsize,
    live: AtomicIsize,
}

unsafe extern "C" fn budget_hook(
    ud: *mut c_void,
    ptr: *mut c_void,
    old: usize,
    new: usize,
) -> *mut c_void {
    const ALIGN: usize = 16;
    // SAFETY: ud is the &Budget given at creation, alive for the handle.
    let b = unsafe { &*(ud as *const Budget) };
    if new == 0 {
        if !ptr.is_null() {
            b.live.fetch_sub(old as isize, Ordering::SeqCst);
            // SAFETY: ptr came from this hook with size old.
            unsafe { dealloc(ptr.cast(), Layout::from_size_align_unchecked(old, ALIGN)) };
        }
        return std::ptr::null_mut();
    }
    if b.left.fetch_sub(1, Ordering::SeqCst) <= 0 {
        return std::ptr::null_mut();
    }
    let Ok(layout) = Layout::from_size_align(new, ALIGN) else {
        return std::ptr::null_mut();
    };
    // SAFETY: a non-zero size; ptr (if any) came from this hook with size old.
    let out = unsafe {
        if ptr.is_null() {
            alloc(layout)
        } else {
            realloc(
                ptr.cast(),
                Layout::from_size_align_unchecked(old, ALIGN),
                new,
            )
        }
    };
    if !out.is_null() {
        let freed = if ptr.is_null() { 0 } else { old as isize };
        b.live.fetch_add(new as isize - freed, Ordering::SeqCst);
    }
    out.cast()
}

/// Runs `steps` on a handle whose k-th allocation fails, for k = 0, 1, ...
/// until all succeed: every failure must be `Error::NoMem` and leak nothing.
fn fail_each_allocation(steps: &dyn Fn(&mut Problem) -> Result<(), Error>) {
    let mut saw_nomem = 0;
    for k in 0..10_000isize {
        let budget = Box::new(Budget {
            left: AtomicIsize::new(k),
            live: AtomicIsize::new(0),
        });
        let ud = &*budget as *const Budget as *mut c_void;
        let mut raw = std::ptr::null_mut();
        // SAFETY: a valid hook; budget outlives the handle (dropped below).
        let rc = unsafe { trifocal::sys::tft_problem_create_with(Some(budget_hook), ud, &mut raw) };
        let result = if rc != trifocal::sys::TFT_OK {
            assert!(raw.is_null());
            Err(Error::from_code(rc, trifocal::strerror(rc)))
        } else {
            // SAFETY: a fresh live handle, owned from here on.
            let mut p = unsafe { Problem::from_raw(raw) }.unwrap();
            let r = steps(&mut p);
            drop(p);
            r
        };
        assert_eq!(
            budget.live.load(Ordering::SeqCst),
            0,
            "k = {k}: leaked bytes"
        );
        match result {
            Ok(()) => {
                assert!(
                    saw_nomem > 0,
                    "the first allocation cannot succeed with k = 0"
                );
                return;
            }
            Err(Error::NoMem(m)) => {
                assert!(
                    m.starts_with(trifocal::strerror(trifocal::sys::TFT_ERR_NOMEM)),
                    "{m}"
                );
                saw_nomem += 1
            }
            Err(e) => panic!("k = {k}: expected NoMem, got {e:?}"),
        }
    }
    panic!("never succeeded");
}

#[test]
fn out_of_memory_at_every_allocation() {
    let pts = points(&cameras(), 9, 61);
    let segs = lines(&cameras(), 4, 62);
    fail_each_allocation(&|p| {
        p.add_points(&pts)?;
        p.add_lines(&segs)?;
        p.add_text("p 1 2 3 4 5 6\n")?;
        p.solve()?;
        Ok(())
    });
}

#[test]
fn out_of_memory_in_refine() {
    let pts = points(&cameras(), 9, 61);
    let segs = lines(&cameras(), 4, 62);
    fail_each_allocation(&|p| {
        p.add_points(&pts)?;
        p.add_lines(&segs)?;
        p.solve()?;
        p.refine()?;
        Ok(())
    });
}

#[test]
fn raw_ownership_round_trip() {
    let p = problem_with(7);
    let raw = p.into_raw();
    // SAFETY: raw came from into_raw and is owned again here.
    let mut q = unsafe { Problem::from_raw(raw) }.unwrap();
    assert_eq!(q.point_count(), 7);
    q.solve().unwrap();
    // SAFETY: NULL is accepted.
    assert!(unsafe { Problem::from_raw(std::ptr::null_mut()) }.is_none());
}
