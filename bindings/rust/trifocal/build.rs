//! Records the library directories found by trifocal-sys (DEP_TRIFOCAL_RPATH,
//! non-system directories of a shared library only) as rpaths of this
//! crate's tests and examples, so that `cargo test` and `cargo run --example
//! demo` find libtrifocal.so without LD_LIBRARY_PATH. trifocal-sys cannot do
//! it for us: cargo applies a build script's link arguments to the targets
//! of its own package only.
use std::env;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if env::var("CARGO_CFG_TARGET_OS").is_ok_and(|os| os == "windows") {
        return;
    }
    if let Some(dirs) = env::var_os("DEP_TRIFOCAL_RPATH") {
        for dir in env::split_paths(&dirs) {
            if !dir.as_os_str().is_empty() {
                println!("cargo:rustc-link-arg=-Wl,-rpath,{}", dir.display());
            }
        }
    }
}
