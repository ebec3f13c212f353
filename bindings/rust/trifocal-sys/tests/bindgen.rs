//! generated.rs, and the two types lib.rs writes by hand, against bindgen's
//! reading of the header (OUT_DIR/bindgen.rs, written by build.rs with the
//! feature `bindgen`): the same functions with the same parameter names and
//! types, the same constants with the same values, nothing missing on
//! either side.
//!
//! Both texts are compared as tokens: comments and whitespace dropped, the
//! paths bindgen spells out (`::std::os::raw::c_int`) cut to the names
//! generated.rs imports (`c_int`), trailing commas dropped.
use std::collections::BTreeMap;

const BINDGEN: &str = include_str!(concat!(env!("OUT_DIR"), "/bindgen.rs"));
const GENERATED: &str = include_str!("../src/generated.rs");
const LIB: &str = include_str!("../src/lib.rs");

/// Integer macros that the header computes from others; abi.py copies only
/// literal ones, and Rust callers compute them from the parts.
const DERIVED: &[&str] = &["TFT_VERSION_NUMBER"];

fn squash(src: &str) -> String {
    let mut out = String::new();
    let mut rest = src;
    // Comments: `//` to the end of the line, `/* ... */` (bindgen's banner).
    while !rest.is_empty() {
        if let Some(r) = rest.strip_prefix("//") {
            rest = r.find('\n').map_or("", |i| &r[i..]);
        } else if let Some(r) = rest.strip_prefix("/*") {
            rest = r.find("*/").map_or("", |i| &r[i + 2..]);
        } else {
            let c = rest.chars().next().unwrap();
            if !c.is_whitespace() {
                out.push(c);
            }
            rest = &rest[c.len_utf8()..];
        }
    }
    for path in ["::std::os::raw::", "::core::ffi::", "::std::option::"] {
        out = out.replace(path, "");
    }
    out.replace(",)", ")").replace(",>", ">").replace(",}", "}")
}

/// `s` starts with `open`: the text inside up to the `close` that balances
/// it, and the text after.
fn balanced(s: &str, open: char, close: char) -> (&str, &str) {
    let mut depth = 0;
    for (i, c) in s.char_indices() {
        if c == open {
            depth += 1;
        } else if c == close {
            depth -= 1;
            if depth == 0 {
                return (&s[1..i], &s[i + 1..]);
            }
        }
    }
    panic!("unbalanced {open}{close} in {s:.80}");
}

/// Splits at the commas outside parentheses and angle brackets.
fn top_level_split(s: &str) -> Vec<&str> {
    let (mut out, mut depth, mut from) = (Vec::new(), 0i32, 0);
    for (i, c) in s.char_indices() {
        match c {
            '(' | '<' | '[' => depth += 1,
            ')' | '>' | ']' => depth -= 1,
            ',' if depth == 0 => {
                out.push(&s[from..i]);
                from = i + 1;
            }
            _ => {}
        }
    }
    if from < s.len() {
        out.push(&s[from..]);
    }
    out
}

/// The items of a squashed text that start with `keyword` (e.g. `pubfn`).
fn items<'a>(s: &'a str, keyword: &str) -> Vec<&'a str> {
    s.match_indices(keyword)
        .map(|(i, _)| &s[i + keyword.len()..])
        .collect()
}

/// name -> "(param: type, ...) -> ret" of every `pub fn`.
fn functions(s: &str) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    for item in items(s, "pubfn") {
        let open = item.find('(').expect("( after a fn name");
        let name = &item[..open];
        let (params, rest) = balanced(&item[open..], '(', ')');
        let ret = rest
            .strip_prefix("->")
            .map_or("", |r| &r[..r.find(';').expect("; after a fn")]);
        let params: Vec<&str> = top_level_split(params);
        let sig = format!(
            "({}) -> {}",
            params.join(", "),
            if ret.is_empty() { "()" } else { ret }
        );
        assert!(out.insert(name.to_string(), sig).is_none(), "{name} twice");
    }
    out
}

/// name -> (type, value) of every `pub const`.
fn constants(s: &str) -> BTreeMap<String, (String, String)> {
    let mut out = BTreeMap::new();
    for item in items(s, "pubconst") {
        let end = item.find(';').expect("; after a const");
        let (name, rest) = item[..end].split_once(':').expect("const NAME: TYPE");
        let (typ, value) = rest.split_once('=').expect("const NAME: TYPE = VALUE");
        out.insert(name.to_string(), (typ.to_string(), value.to_string()));
    }
    out
}

/// name -> right-hand side of every `pub type`.
fn types(s: &str) -> BTreeMap<String, String> {
    items(s, "pubtype")
        .into_iter()
        .map(|item| {
            let (name, rest) = item.split_once('=').expect("type NAME = ...");
            (
                name.to_string(),
                rest[..rest.find(';').unwrap()].to_string(),
            )
        })
        .collect()
}

/// A squashed signature made readable again for a message.
fn pretty(sig: &str) -> String {
    sig.replace("*const", "*const ")
        .replace("*mut", "*mut ")
        .replace(':', ": ")
}

fn int(value: &str) -> i64 {
    value
        .parse()
        .unwrap_or_else(|_| panic!("{value} is not an integer"))
}

/// Every difference between the two sides, one line each.
fn differences() -> Vec<String> {
    let (bg, gen, lib) = (squash(BINDGEN), squash(GENERATED), squash(LIB));
    let mut errors = Vec::new();

    let (want, have) = (functions(&bg), functions(&gen));
    assert!(
        want.len() >= 50,
        "bindgen gave only {} functions",
        want.len()
    );
    for (name, sig) in &want {
        match have.get(name) {
            None => errors.push(format!(
                "fn {name}{}: in the header, not in generated.rs",
                pretty(sig)
            )),
            Some(s) if s != sig => errors.push(format!(
                "fn {name}: header {}, generated.rs {}",
                pretty(sig),
                pretty(s)
            )),
            Some(_) => {}
        }
    }
    for name in have.keys().filter(|n| !want.contains_key(*n)) {
        errors.push(format!("fn {name}: in generated.rs, not in the header"));
    }

    let (want, have) = (constants(&bg), constants(&gen));
    for (name, (_, value)) in &want {
        match have.get(name) {
            None if DERIVED.contains(&name.as_str()) => {}
            None => errors.push(format!(
                "{name} = {value}: in the header, not in generated.rs"
            )),
            Some((_, v)) if int(v) != int(value) => {
                errors.push(format!("{name}: header {value}, generated.rs {v}"))
            }
            Some(_) => {}
        }
    }
    let part = |p: &str| int(&want[&format!("TFT_VERSION_{p}")].1);
    let (major, minor, patch) = (part("MAJOR"), part("MINOR"), part("PATCH"));
    let number = major * 1_000_000 + minor * 1000 + patch;
    if int(&want["TFT_VERSION_NUMBER"].1) != number {
        errors.push(format!("TFT_VERSION_NUMBER is not {number}"));
    }
    for (name, (typ, value)) in &have {
        if name == "TFT_VERSION_STRING" {
            let v = format!("\"{major}.{minor}.{patch}\"");
            if typ != "&str" || *value != v {
                errors.push(format!("TFT_VERSION_STRING: {typ} {value}, not &str {v}"));
            }
        } else if !want.contains_key(name) {
            errors.push(format!("{name}: in generated.rs, not in the header"));
        }
    }

    // Types: the C enums are plain integers (their constants are compared
    // above); the handle is opaque; the hook is written in lib.rs.
    let (want, have) = (types(&bg), types(&lib));
    for (name, rhs) in &want {
        let ok = match name.as_str() {
            "tft_alloc_fn" => have.get(name) == Some(rhs),
            _ => rhs == "c_uint" || rhs == "c_int",
        };
        if !ok {
            errors.push(format!(
                "type {name} = {} in the header; lib.rs: {}",
                pretty(rhs),
                have.get(name).map_or("none".into(), |t| pretty(t))
            ));
        }
    }
    if !bg.contains("pubstructtft_problem{_unused:[u8;0]}") {
        errors.push("tft_problem is not an opaque struct in the header".into());
    }
    if !lib.contains("#[repr(C)]pubstructtft_problem{_opaque:[u8;0],") {
        errors.push("lib.rs: tft_problem is not a #[repr(C)] zero-sized struct".into());
    }
    errors
}

#[test]
fn generated_rs_matches_bindgen() {
    let errors = differences();
    assert!(
        errors.is_empty(),
        "generated.rs / lib.rs differ from bindgen's reading of the header \
         (run bindings/abi.py write):\n  {}",
        errors.join("\n  ")
    );
}

#[test]
fn the_comparison_sees_a_change() {
    // One type changed, one function dropped: both must be reported.
    let broken = GENERATED
        .replace("seed: u64", "seed: u32")
        .replace("pub fn tft_solve(p: *mut tft_problem) -> c_int;", "");
    assert_ne!(broken, GENERATED);
    let (bg, gen) = (functions(&squash(BINDGEN)), functions(&squash(&broken)));
    assert_ne!(bg.get("tft_solve_robust"), gen.get("tft_solve_robust"));
    assert!(bg.contains_key("tft_solve") && !gen.contains_key("tft_solve"));
}
