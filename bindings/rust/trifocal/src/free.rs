//! Free functions on raw arrays (no handle) and the library version.
use trifocal_sys as sys;

use crate::error::{c_str_static, check_free, Result};

/// Version of the linked library, "M.m.p".
pub fn version() -> &'static str {
    // SAFETY: static storage, never NULL.
    unsafe { c_str_static(sys::tft_version()) }
}

/// `M * 1000000 + m * 1000 + p` of the linked library.
pub fn version_number() -> i32 {
    // SAFETY: no arguments.
    unsafe { sys::tft_version_number() }
}

/// ABI major version of the linked library (the SONAME's number).
pub fn abi_version() -> i32 {
    // SAFETY: no arguments.
    unsafe { sys::tft_abi_version() }
}

/// Tensor of three 3x4 cameras (eq. 3 generalised to any P1 of rank 3),
/// unit norm, largest entry positive. `Error::Degenerate` if it vanishes,
/// `Error::NonFinite` for NaN/Inf entries.
pub fn tensor_from_cameras(p1: &[f64; 12], p2: &[f64; 12], p3: &[f64; 12]) -> Result<[f64; 27]> {
    let mut t = [0.0; 27];
    // SAFETY: arrays of the documented sizes.
    let rc = unsafe {
        sys::tft_tensor_from_cameras(p1.as_ptr(), p2.as_ptr(), p3.as_ptr(), t.as_mut_ptr())
    };
    check_free(rc, "tensor_from_cameras")?;
    Ok(t)
}

/// Point transfer to view 3 (eq. 7) from the points `x1`, `x2` (pixels).
pub fn transfer_point(t: &[f64; 27], x1: &[f64; 2], x2: &[f64; 2]) -> Result<[f64; 2]> {
    let mut x3 = [0.0; 2];
    // SAFETY: arrays of the documented sizes.
    let rc =
        unsafe { sys::tft_transfer_point(t.as_ptr(), x1.as_ptr(), x2.as_ptr(), x3.as_mut_ptr()) };
    check_free(rc, "transfer_point")?;
    Ok(x3)
}

/// Line transfer to view 1 (eq. 4): `l1_i ~ l2_j l3_k T_i^{jk}`, unit norm.
pub fn transfer_line(t: &[f64; 27], l2: &[f64; 3], l3: &[f64; 3]) -> Result<[f64; 3]> {
    let mut l1 = [0.0; 3];
    // SAFETY: arrays of the documented sizes.
    let rc =
        unsafe { sys::tft_transfer_line(t.as_ptr(), l2.as_ptr(), l3.as_ptr(), l1.as_mut_ptr()) };
    check_free(rc, "transfer_line")?;
    Ok(l1)
}

/// The tensor in new image coordinates `x'_v = H_v x_v` (eq. 12), unit
/// norm, largest entry positive. `Error::Degenerate` if H1 is singular.
pub fn tensor_transform(
    t: &[f64; 27],
    h1: &[f64; 9],
    h2: &[f64; 9],
    h3: &[f64; 9],
) -> Result<[f64; 27]> {
    let mut out = [0.0; 27];
    // SAFETY: arrays of the documented sizes.
    let rc = unsafe {
        sys::tft_tensor_transform(
            t.as_ptr(),
            h1.as_ptr(),
            h2.as_ptr(),
            h3.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    check_free(rc, "tensor_transform")?;
    Ok(out)
}

/// Epipoles `(e21, e31)` of a tensor (Proposition 2).
pub fn epipoles_from_tensor(t: &[f64; 27]) -> Result<([f64; 3], [f64; 3])> {
    let (mut a, mut b) = ([0.0; 3], [0.0; 3]);
    // SAFETY: arrays of the documented sizes.
    let rc = unsafe { sys::tft_epipoles_from_tensor(t.as_ptr(), a.as_mut_ptr(), b.as_mut_ptr()) };
    check_free(rc, "epipoles_from_tensor")?;
    Ok((a, b))
}

/// Fundamental matrices `(F21, F31)` of a tensor (eq. 15), unit norm.
pub fn fundamental_from_tensor(t: &[f64; 27]) -> Result<([f64; 9], [f64; 9])> {
    let (mut a, mut b) = ([0.0; 9], [0.0; 9]);
    // SAFETY: arrays of the documented sizes.
    let rc =
        unsafe { sys::tft_fundamental_from_tensor(t.as_ptr(), a.as_mut_ptr(), b.as_mut_ptr()) };
    check_free(rc, "fundamental_from_tensor")?;
    Ok((a, b))
}
