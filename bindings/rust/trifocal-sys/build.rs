//! Finds libtrifocal for linking.
//!
//! 1. `TRIFOCAL_LIB_DIR`: the directory holding `libtrifocal.so` (or `.dylib`,
//!    `.a`); linked from there and, on ELF/Mach-O targets, recorded as an
//!    rpath of this crate's tests so that they run without LD_LIBRARY_PATH.
//! 2. otherwise `pkg-config` for the package `trifocal` (honours
//!    PKG_CONFIG_PATH), version >= 0.1.0.
//! 3. otherwise a panic saying what was tried.
//!
//! The library directories are passed on to dependent crates as
//! `DEP_TRIFOCAL_LIB_DIR` (a PATH-style list), the include directories as
//! `DEP_TRIFOCAL_INCLUDE`.
use std::env;
use std::path::{Path, PathBuf};

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-env-changed=TRIFOCAL_LIB_DIR");
    println!("cargo:rerun-if-env-changed=PKG_CONFIG_PATH");

    if let Some(dir) = env::var_os("TRIFOCAL_LIB_DIR") {
        let dir = PathBuf::from(dir);
        if !has_library(&dir) {
            panic!(
                "\n\ntrifocal-sys: TRIFOCAL_LIB_DIR is set to {:?}, but that directory \
                 holds no libtrifocal.so / libtrifocal.dylib / libtrifocal.a / trifocal.lib.\n\
                 Point it at the lib/ directory of an installed libtrifocal \
                 (cmake --install BUILD --prefix PREFIX gives PREFIX/lib) or unset it \
                 to use pkg-config.\n\n",
                dir
            );
        }
        let dir = dir.canonicalize().unwrap_or(dir);
        println!("cargo:rustc-link-search=native={}", dir.display());
        println!("cargo:rustc-link-lib=trifocal");
        emit_dirs(&[dir], &[]);
        return;
    }

    match pkg_config::Config::new()
        .atleast_version("0.1.0")
        .probe("trifocal")
    {
        Ok(lib) => {
            // pkg-config has printed the link-search and link-lib lines.
            let dirs: Vec<PathBuf> = lib
                .link_paths
                .iter()
                .map(|p| p.canonicalize().unwrap_or_else(|_| p.clone()))
                .collect();
            emit_dirs(&dirs, &lib.include_paths);
        }
        Err(err) => panic!(
            "\n\ntrifocal-sys: cannot find libtrifocal. Tried:\n\
             \x20 1. the environment variable TRIFOCAL_LIB_DIR: not set;\n\
             \x20 2. pkg-config --atleast-version 0.1.0 trifocal: {}\n\
             Fix: build and install the C library (cmake -S . -B build && \
             cmake --build build && cmake --install build --prefix PREFIX), then either \
             export TRIFOCAL_LIB_DIR=PREFIX/lib or add the directory holding trifocal.pc \
             (PREFIX/lib/pkgconfig) to PKG_CONFIG_PATH.\n\n",
            err.to_string().replace('\n', "\n     ")
        ),
    }
}

fn has_library(dir: &Path) -> bool {
    [
        "libtrifocal.so",
        "libtrifocal.dylib",
        "libtrifocal.a",
        "trifocal.lib",
    ]
    .iter()
    .any(|name| dir.join(name).exists())
}

/// Directories the dynamic loader searches anyway: no rpath for them.
fn is_system_dir(dir: &Path) -> bool {
    let s = dir.to_string_lossy();
    let s = s.trim_end_matches('/');
    let multiarch = |base: &str| {
        s.strip_prefix(base)
            .is_some_and(|rest| !rest.contains('/') && rest.ends_with("-linux-gnu"))
    };
    matches!(s, "/lib" | "/lib64" | "/usr/lib" | "/usr/lib64")
        || multiarch("/lib/")
        || multiarch("/usr/lib/")
}

fn emit_dirs(lib_dirs: &[PathBuf], include_dirs: &[PathBuf]) {
    let os = env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    let rpath_ok = os != "windows";
    let mut rpath_dirs = Vec::new();
    for dir in lib_dirs {
        if rpath_ok && !is_system_dir(dir) {
            // Applies to this crate's own tests; dependents read DEP_TRIFOCAL_LIB_DIR.
            println!("cargo:rustc-link-arg=-Wl,-rpath,{}", dir.display());
            rpath_dirs.push(dir.clone());
        }
    }
    if let Ok(joined) = env::join_paths(lib_dirs) {
        println!("cargo:lib_dir={}", joined.to_string_lossy());
    }
    if let Ok(joined) = env::join_paths(&rpath_dirs) {
        println!("cargo:rpath={}", joined.to_string_lossy());
    }
    if let Ok(joined) = env::join_paths(include_dirs) {
        println!("cargo:include={}", joined.to_string_lossy());
    }
}
