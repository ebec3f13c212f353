//! Finds or builds libtrifocal, checks that its header is this crate's
//! version, and with the feature `bindgen` runs bindgen on that header.
//!
//! Where the library comes from (the first that applies):
//! 1. feature `bundled`: the C sources, built by CMake (the `cmake` crate)
//!    into a static library, linked with the system's LAPACKE and OpenBLAS
//!    found by pkg-config. The sources are `csrc/` inside this crate when a
//!    packaging step filled it (`../vendor-csrc.sh`), else the repository
//!    this crate sits in (three levels up).
//! 2. `TRIFOCAL_LIB_DIR`: the directory that holds libtrifocal.so (.dylib).
//! 3. `pkg-config trifocal` (honours PKG_CONFIG_PATH), of this crate's version.
//!
//! A shared library outside the loader's default directories is recorded as
//! an rpath. Cargo applies a build script's link arguments to its own
//! package only, so this covers trifocal-sys's tests; dependents get the
//! directories as DEP_TRIFOCAL_RPATH (the `links` metadata) and record them
//! in their own build scripts, as the trifocal crate does for its tests and
//! examples. Also passed on: DEP_TRIFOCAL_LIB_DIR and DEP_TRIFOCAL_INCLUDE
//! (PATH-style lists).
//!
//! The header checked is TRIFOCAL_HEADER if set, else the one that comes
//! with the library; its TFT_VERSION_MAJOR.MINOR.PATCH must equal this
//! crate's version, because generated.rs declares exactly that version.
use std::env;
use std::path::{Path, PathBuf};

/// Where the library was found.
struct Found {
    lib_dirs: Vec<PathBuf>,
    include_dirs: Vec<PathBuf>,
    /// Directories of a shared library that the loader does not search.
    rpath: Vec<PathBuf>,
}

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    for var in ["TRIFOCAL_LIB_DIR", "TRIFOCAL_HEADER", "PKG_CONFIG_PATH"] {
        println!("cargo:rerun-if-env-changed={var}");
    }
    let found = locate();
    let header = env::var_os("TRIFOCAL_HEADER")
        .map(PathBuf::from)
        .or_else(|| {
            found
                .include_dirs
                .iter()
                .map(|dir| dir.join("trifocal.h"))
                .find(|h| h.is_file())
        });
    match &header {
        Some(h) => check_version(h),
        None => println!(
            "cargo:warning=trifocal-sys: no trifocal.h next to the library; set \
             TRIFOCAL_HEADER to check that it is version {}",
            crate_version()
        ),
    }
    emit(&found);
    #[cfg(feature = "bindgen")]
    run_bindgen(header.as_deref());
}

fn crate_version() -> String {
    env::var("CARGO_PKG_VERSION").expect("cargo sets CARGO_PKG_VERSION")
}

#[cfg(feature = "bundled")]
fn locate() -> Found {
    bundled()
}

#[cfg(not(feature = "bundled"))]
fn locate() -> Found {
    match env::var_os("TRIFOCAL_LIB_DIR") {
        Some(dir) => from_dir(PathBuf::from(dir)),
        None => from_pkg_config(),
    }
}

#[cfg(not(feature = "bundled"))]
fn from_dir(dir: PathBuf) -> Found {
    let names = [
        "libtrifocal.so",
        "libtrifocal.dylib",
        "libtrifocal.a",
        "trifocal.lib",
    ];
    if !names.iter().any(|name| dir.join(name).exists()) {
        panic!(
            "\n\ntrifocal-sys: TRIFOCAL_LIB_DIR is {dir:?}, but that directory holds no \
             {}.\nPoint it at the lib/ directory of an installed libtrifocal (cmake \
             --install BUILD --prefix PREFIX gives PREFIX/lib), or unset it to use \
             pkg-config.\n\n",
            names.join(" / ")
        );
    }
    let dir = dir.canonicalize().unwrap_or(dir);
    println!("cargo:rustc-link-search=native={}", dir.display());
    println!("cargo:rustc-link-lib=trifocal");
    // An installed tree has the header in PREFIX/include.
    let include: Vec<PathBuf> = dir
        .parent()
        .map(|p| p.join("include"))
        .into_iter()
        .collect();
    Found {
        rpath: rpath_dirs(std::slice::from_ref(&dir)),
        lib_dirs: vec![dir],
        include_dirs: include,
    }
}

#[cfg(not(feature = "bundled"))]
fn from_pkg_config() -> Found {
    let version = crate_version();
    match pkg_config::Config::new()
        .exactly_version(&version)
        .probe("trifocal")
    {
        // pkg-config has printed the link-search and link-lib lines.
        Ok(lib) => {
            let dirs: Vec<PathBuf> = lib
                .link_paths
                .iter()
                .map(|p| p.canonicalize().unwrap_or_else(|_| p.clone()))
                .collect();
            Found {
                rpath: rpath_dirs(&dirs),
                lib_dirs: dirs,
                include_dirs: lib.include_paths,
            }
        }
        Err(err) => panic!(
            "\n\ntrifocal-sys: cannot find libtrifocal {version}. Tried:\n\
             \x20 1. the feature `bundled` (build the C sources): not enabled;\n\
             \x20 2. the environment variable TRIFOCAL_LIB_DIR: not set;\n\
             \x20 3. pkg-config trifocal, version {version} exactly: {}\n\
             Fix: install the C library (cmake -S . -B build && cmake --build build && \
             cmake --install build --prefix PREFIX) and add PREFIX/lib/pkgconfig to \
             PKG_CONFIG_PATH (or export TRIFOCAL_LIB_DIR=PREFIX/lib), or enable the \
             feature `bundled`.\n\n",
            err.to_string().replace('\n', "\n     ")
        ),
    }
}

/// The directories that need an rpath: not on Windows (no rpath), and not
/// the ones the dynamic loader searches anyway.
#[cfg(not(feature = "bundled"))]
fn rpath_dirs(dirs: &[PathBuf]) -> Vec<PathBuf> {
    if env::var("CARGO_CFG_TARGET_OS").is_ok_and(|os| os == "windows") {
        return Vec::new();
    }
    dirs.iter().filter(|d| !is_system_dir(d)).cloned().collect()
}

#[cfg(not(feature = "bundled"))]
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

/// Builds the static library from the C sources and links it.
#[cfg(feature = "bundled")]
fn bundled() -> Found {
    let src = c_sources();
    for part in ["CMakeLists.txt", "cmake", "include", "src"] {
        println!("cargo:rerun-if-changed={}", src.join(part).display());
    }
    let out = cmake::Config::new(&src)
        // The library only: the tests need Check, and the CLI and
        // benchmarks would more than double the build time.
        .define("TFT_BUILD_TESTS", "OFF")
        .define("TFT_BUILD_BENCH", "OFF")
        .define("TFT_BUILD_CLI", "OFF")
        // Optimised whatever cargo's profile: nobody steps through the
        // numerical core from Rust, and a -O0 core slows every test.
        .profile("Release")
        .build_target("trifocal_static")
        .build();
    let lib_dir = out.join("build").join("src");
    println!("cargo:rustc-link-search=native={}", lib_dir.display());
    println!("cargo:rustc-link-lib=static=trifocal");
    link_private_deps(&out.join("build").join("trifocal.pc"));
    Found {
        lib_dirs: vec![lib_dir],
        include_dirs: vec![src.join("include")],
        rpath: Vec::new(),
    }
}

/// Links what libtrifocal.a leaves to the final link, as the trifocal.pc
/// that CMake configured says (cmake/trifocal.pc.in, the one list of them):
/// the packages of Requires.private through pkg-config (LAPACKE, OpenBLAS),
/// the `-l` flags of Libs.private directly.
#[cfg(feature = "bundled")]
fn link_private_deps(pc: &Path) {
    let text = std::fs::read_to_string(pc)
        .unwrap_or_else(|e| panic!("\n\ntrifocal-sys (bundled): cannot read {pc:?}: {e}\n\n"));
    let field = |name: &str| -> Vec<String> {
        let line = text
            .lines()
            .find_map(|l| l.strip_prefix(name))
            .unwrap_or("");
        line.split(|c: char| c == ',' || c.is_whitespace())
            .filter(|w| !w.is_empty())
            .map(str::to_string)
            .collect()
    };
    let mut words = field("Requires.private:").into_iter();
    while let Some(package) = words.next() {
        if package.starts_with(['<', '>', '=', '!']) {
            // A version bound ("lapacke >= 3.9"): CMake's configure step,
            // which needed the same packages, has checked it.
            words.next();
            continue;
        }
        if let Err(err) = pkg_config::probe_library(&package) {
            panic!(
                "\n\ntrifocal-sys (bundled): pkg-config {package}: {err}\n(Debian: apt-get \
                 install liblapacke-dev libopenblas-dev)\n\n"
            );
        }
    }
    for lib in field("Libs.private:") {
        if let Some(name) = lib.strip_prefix("-l") {
            println!("cargo:rustc-link-lib={name}");
        }
    }
}

/// `csrc/` of a packaged crate, else the repository around this crate.
#[cfg(feature = "bundled")]
fn c_sources() -> PathBuf {
    let manifest = PathBuf::from(env::var_os("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let candidates = [manifest.join("csrc"), manifest.join("../../..")];
    for dir in &candidates {
        if dir.join("CMakeLists.txt").is_file() && dir.join("include/trifocal.h").is_file() {
            return dir.canonicalize().unwrap_or_else(|_| dir.clone());
        }
    }
    panic!(
        "\n\ntrifocal-sys (bundled): no C sources in {:?} (a packaged crate) nor in {:?} \
         (the repository). Fill csrc/ with bindings/rust/vendor-csrc.sh.\n\n",
        candidates[0], candidates[1]
    );
}

fn emit(found: &Found) {
    for dir in &found.rpath {
        println!("cargo:rustc-link-arg=-Wl,-rpath,{}", dir.display());
    }
    for (key, dirs) in [
        ("lib_dir", &found.lib_dirs),
        ("rpath", &found.rpath),
        ("include", &found.include_dirs),
    ] {
        if let Ok(joined) = env::join_paths(dirs) {
            println!("cargo:{key}={}", joined.to_string_lossy());
        }
    }
}

/// Panics unless the header's TFT_VERSION_MAJOR.MINOR.PATCH is this crate's
/// version.
fn check_version(header: &Path) {
    println!("cargo:rerun-if-changed={}", header.display());
    let text = std::fs::read_to_string(header)
        .unwrap_or_else(|e| panic!("\n\ntrifocal-sys: cannot read {header:?}: {e}\n\n"));
    let part = |name: &str| -> String {
        for line in text.lines() {
            let mut words = line.split_whitespace();
            if words.next() == Some("#define") && words.next() == Some(name) {
                if let Some(n) = words.next().filter(|w| w.parse::<u32>().is_ok()) {
                    return n.to_string();
                }
            }
        }
        panic!("\n\ntrifocal-sys: {header:?} has no `#define {name} <number>`\n\n")
    };
    let found = ["MAJOR", "MINOR", "PATCH"]
        .map(|p| part(&format!("TFT_VERSION_{p}")))
        .join(".");
    let want = crate_version();
    if found != want {
        panic!(
            "\n\ntrifocal-sys {want} declares the API of libtrifocal {want}, but {header:?} \
             is version {found}. Build against libtrifocal {want}, or use the \
             trifocal-sys of version {found}.\n\n"
        );
    }
}

/// OUT_DIR/bindgen.rs: bindgen's reading of the header, which
/// tests/bindgen.rs compares with generated.rs.
#[cfg(feature = "bindgen")]
fn run_bindgen(header: Option<&Path>) {
    let header = header.unwrap_or_else(|| {
        panic!("\n\ntrifocal-sys: the feature bindgen needs the header: set TRIFOCAL_HEADER\n\n")
    });
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("set by cargo")).join("bindgen.rs");
    bindgen::Builder::default()
        .header(header.to_string_lossy())
        .allowlist_function("tft_.*")
        .allowlist_type("tft_.*")
        .allowlist_var("TFT_.*")
        // C enums as plain constants with their C names, as in generated.rs.
        .default_enum_style(bindgen::EnumVariation::Consts)
        .prepend_enum_name(false)
        .generate_comments(false)
        .layout_tests(false)
        // The test reads tokens, not layout: no rustfmt needed.
        .formatter(bindgen::Formatter::None)
        .generate()
        .unwrap_or_else(|e| panic!("\n\ntrifocal-sys: bindgen on {header:?}: {e}\n\n"))
        .write_to_file(&out)
        .unwrap_or_else(|e| panic!("\n\ntrifocal-sys: cannot write {out:?}: {e}\n\n"));
}
