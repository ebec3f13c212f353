//! The library's option table (`tft_option_*`): every option's name, kind,
//! range, default and help, and the names of enum values. Everything this
//! crate says about options by name comes from here, so it cannot drift
//! from the library.
use std::ffi::{c_char, c_int, CString};
use trifocal_sys as sys;

use crate::error::{c_str_static, Error, Result};

/// What an option's value is (`tft_option_type`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum OptionType {
    /// An integer.
    Int,
    /// Any double in the range.
    Real,
    /// An integer naming a choice, `min ..= max`, each with a name.
    Enum,
    /// A type this version of the crate does not know.
    Other(i32),
}

/// One row of the option table.
#[derive(Debug, Clone, PartialEq)]
pub struct OptionInfo {
    /// The `TFT_OPT_*` key.
    pub key: i32,
    /// The lower-case name (`"camera_method"`).
    pub name: &'static str,
    pub kind: OptionType,
    pub min: f64,
    /// Whether `min` itself is excluded (the range is `(min, max]`).
    pub min_excluded: bool,
    /// Whether `min` and `max` are the only values, not the range between
    /// them (`equations_per_point`: 4 or 9).
    pub min_or_max: bool,
    /// `f64::INFINITY`: no upper bound.
    pub max: f64,
    pub default: f64,
    /// One line of help.
    pub help: &'static str,
}

/// Every option of the linked library, in key order.
pub fn option_table() -> Vec<OptionInfo> {
    // SAFETY: no arguments.
    let count = unsafe { sys::tft_option_count() };
    (1..=count).filter_map(OptionInfo::of).collect()
}

impl OptionInfo {
    /// The row of a `TFT_OPT_*` key, `None` for an unknown key.
    pub fn of(key: i32) -> Option<OptionInfo> {
        let mut name: *const c_char = std::ptr::null();
        let (mut kind, mut flags) = (0 as c_int, 0 as c_int);
        let (mut min, mut max, mut default) = (0.0, 0.0, 0.0);
        // SAFETY: valid out pointers; name and help are static strings.
        let (rc, help) = unsafe {
            let rc = sys::tft_option_info(
                key,
                &mut name,
                &mut kind,
                &mut flags,
                &mut min,
                &mut max,
                &mut default,
            );
            (rc, c_str_static(sys::tft_option_help(key)))
        };
        if rc != sys::TFT_OK {
            return None;
        }
        Some(OptionInfo {
            key,
            // SAFETY: a static string of the table.
            name: unsafe { c_str_static(name) },
            kind: match kind {
                sys::TFT_OPTION_INT => OptionType::Int,
                sys::TFT_OPTION_REAL => OptionType::Real,
                sys::TFT_OPTION_ENUM => OptionType::Enum,
                other => OptionType::Other(other),
            },
            min,
            min_excluded: flags & sys::TFT_OPTION_MIN_EXCLUDED != 0,
            min_or_max: flags & sys::TFT_OPTION_MIN_OR_MAX != 0,
            max,
            default,
            help,
        })
    }

    /// The row of an option name ('-' and '_' alike), `None` if the library
    /// has no such option.
    pub fn by_name(name: &str) -> Option<OptionInfo> {
        let name = CString::new(name).ok()?;
        let mut key = 0;
        // SAFETY: a NUL-terminated string and a valid out pointer.
        let rc = unsafe { sys::tft_option_key(name.as_ptr(), &mut key) };
        if rc == sys::TFT_OK {
            OptionInfo::of(key)
        } else {
            None
        }
    }

    /// The name of a value of an enum option (`"closed-form"`), `None` for
    /// another kind of option or a value without a name.
    pub fn value_name(&self, value: i32) -> Option<&'static str> {
        // SAFETY: NULL or a static string.
        let name = unsafe { sys::tft_option_value_name(self.key, value) };
        // SAFETY: as above.
        (!name.is_null()).then(|| unsafe { c_str_static(name) })
    }

    /// The names of an enum option's values, from `min` to `max` (empty for
    /// other kinds).
    pub fn value_names(&self) -> Vec<&'static str> {
        if self.kind != OptionType::Enum {
            return Vec::new();
        }
        (self.min as i32..=self.max as i32)
            .filter_map(|v| self.value_name(v))
            .collect()
    }

    /// A value given as text: a number, or for an enum option one of its
    /// value names. The range is the library's to check when the value is
    /// set; here only text that is neither gives `Error::InvalidArgument`.
    pub fn parse_value(&self, text: &str) -> Result<f64> {
        let text = text.trim();
        if self.kind == OptionType::Enum {
            if let Ok(c) = CString::new(text) {
                let mut v = 0.0;
                // SAFETY: a NUL-terminated string and a valid out pointer.
                if unsafe { sys::tft_option_value(self.key, c.as_ptr(), &mut v) } == sys::TFT_OK {
                    return Ok(v);
                }
            }
        }
        text.parse::<f64>().map_err(|_| {
            let want = match self.kind {
                OptionType::Enum => format!("one of {}", self.value_names().join(", ")),
                _ => "a number".to_string(),
            };
            Error::invalid(format_args!(
                "option {} takes {want}, not {text:?}",
                self.name
            ))
        })
    }

    /// A value as text that `parse_value` reads back: an enum's value name,
    /// an integer's digits, a real's shortest round-trip form (`1e-12`).
    pub fn value_text(&self, value: f64) -> String {
        match (self.kind, self.value_name(value as i32)) {
            (OptionType::Enum, Some(name)) => name.to_string(),
            (OptionType::Int, _) => format!("{}", value as i64),
            _ => format!("{value:?}"),
        }
    }
}

/// `Error::InvalidArgument` for an option name the library does not have,
/// listing the ones it has.
pub(crate) fn unknown_option(name: &str) -> Error {
    let names: Vec<&str> = option_table().iter().map(|o| o.name).collect();
    Error::invalid(format_args!(
        "unknown option {name:?} (options: {})",
        names.join(", ")
    ))
}
