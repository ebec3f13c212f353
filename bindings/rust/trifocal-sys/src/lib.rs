//! Raw FFI declarations of libtrifocal (`include/trifocal.h`, C99, stable C
//! ABI, ABI major version 1).
//!
//! Every constant (the C enums and integer macros, as `c_int`) and every
//! `TFT_API` function comes from `generated.rs`, which `bindings/abi.py`
//! writes from the header; nothing here retypes them. Only the two types
//! that the generator refers to are written by hand below. With the feature
//! `bindgen`, `tests/bindgen.rs` checks all of it against bindgen's reading
//! of the header.
//!
//! All functions are `unsafe`: pointer arguments must point to arrays of the
//! sizes the header documents (for example `tft_get_points` writes `3 * n`
//! doubles where `n` comes from `tft_point_count`; an output of zero length
//! may be NULL). Use the `trifocal` crate for a safe interface.
//!
//! Linking is `build.rs`'s business: pkg-config, `TRIFOCAL_LIB_DIR`, or the
//! C sources with the feature `bundled` (see the crate's README).
#![no_std]

use core::ffi::c_void;

#[allow(non_snake_case)] // parameter names are the header's (P, T, F21, ...)
#[rustfmt::skip] // abi.py's layout: `abi.py check` compares it byte for byte
mod generated;
pub use generated::*;

/// Opaque problem handle (`typedef struct tft_problem tft_problem`): only
/// ever used behind a pointer that `tft_problem_create*` returned.
#[allow(non_camel_case_types)]
#[repr(C)]
pub struct tft_problem {
    _opaque: [u8; 0],
    // Not Send, not Sync, not Unpin: the C side owns the memory and its rules.
    _marker: core::marker::PhantomData<(*mut u8, core::marker::PhantomPinned)>,
}

/// Allocation hook, realloc-style (`tft_alloc_fn`): `new_size == 0` frees
/// `ptr` and returns NULL; otherwise a block of `new_size` bytes aligned for
/// `double`, keeping `min(old_size, new_size)` bytes of `ptr`, or NULL with
/// `ptr` untouched. `ud` is passed through. `None` is a NULL hook.
#[allow(non_camel_case_types)]
pub type tft_alloc_fn = Option<
    unsafe extern "C" fn(
        ud: *mut c_void,
        ptr: *mut c_void,
        old_size: usize,
        new_size: usize,
    ) -> *mut c_void,
>;
