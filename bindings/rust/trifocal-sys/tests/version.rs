//! One version everywhere: Cargo.toml, the header that generated.rs comes
//! from, and the library linked (build.rs also checks the header found).
use std::ffi::CStr;
use trifocal_sys as sys;

#[test]
fn crate_version_is_the_headers() {
    let parts = format!(
        "{}.{}.{}",
        sys::TFT_VERSION_MAJOR,
        sys::TFT_VERSION_MINOR,
        sys::TFT_VERSION_PATCH
    );
    assert_eq!(parts, sys::TFT_VERSION_STRING);
    assert_eq!(
        env!("CARGO_PKG_VERSION"),
        sys::TFT_VERSION_STRING,
        "bindings/rust/Cargo.toml's version must be the header's"
    );
}

#[test]
fn linked_library_is_the_headers() {
    // SAFETY: static NUL-terminated string, never NULL.
    let v = unsafe { CStr::from_ptr(sys::tft_version()) };
    assert_eq!(v.to_str().unwrap(), sys::TFT_VERSION_STRING);
    let number =
        sys::TFT_VERSION_MAJOR * 1_000_000 + sys::TFT_VERSION_MINOR * 1000 + sys::TFT_VERSION_PATCH;
    // SAFETY: no arguments.
    assert_eq!(unsafe { sys::tft_version_number() }, number);
    // SAFETY: no arguments.
    assert_eq!(unsafe { sys::tft_abi_version() }, sys::TFT_ABI_VERSION);
}
