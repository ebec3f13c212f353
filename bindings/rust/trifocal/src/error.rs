//! The error type: one variant per libtrifocal status code.
use std::ffi::{c_int, CStr};
use std::fmt;
use trifocal_sys as sys;

/// A failed libtrifocal call. Each variant is one status code of the C
/// library (`tft_status`) and carries its message: the handle's
/// `tft_errmsg` when the call had a handle, else `tft_strerror(code)`
/// (plus what the wrapper knows, e.g. the line of a text error).
///
/// Errors detected on the Rust side before the C library is called (a flat
/// slice whose length is not a multiple of the row size, a structure array
/// whose length differs from the number of correspondences) are reported
/// as [`Error::InvalidArgument`], exactly as the library reports its own.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Error {
    /// `TFT_ERR_INVALID_ARGUMENT`: wrong shape, bad option value or name.
    InvalidArgument(String),
    /// `TFT_ERR_NONFINITE`: a NaN or Inf coordinate or value.
    NonFinite(String),
    /// `TFT_ERR_ZERO_LENGTH`: a segment whose endpoints coincide.
    ZeroLength(String),
    /// `TFT_ERR_TOO_FEW`: `2 * lines + 4 * points < 26`.
    TooFew(String),
    /// `TFT_ERR_COINCIDENT`: all points of one image are identical.
    Coincident(String),
    /// `TFT_ERR_COLLINEAR`: all points of one image lie on a line.
    Collinear(String),
    /// `TFT_ERR_DEGENERATE`: tensor or cameras not determined.
    Degenerate(String),
    /// `TFT_ERR_NO_CONVERGENCE`: an iteration did not converge.
    NoConvergence(String),
    /// `TFT_ERR_NOMEM`: the allocator returned NULL.
    NoMem(String),
    /// `TFT_ERR_LAPACK`: LAPACK reported a failure.
    Lapack(String),
    /// `TFT_ERR_MISUSE`: not a live handle (cannot happen through this crate).
    Misuse(String),
    /// `TFT_ERR_NOT_SOLVED`: a result was asked before `solve()` (or the
    /// refinement report before `refine()`).
    NotSolved(String),
    /// `TFT_ERR_PARSE`: malformed correspondence text.
    Parse(String),
    /// `TFT_ERR_PLANAR`: all points on one plane, no line off it.
    Planar(String),
    /// `TFT_ERR_CONCURRENT`: all lines through one 3D point.
    Concurrent(String),
    /// `TFT_ERR_COINCIDENT_CENTRES`: two camera centres coincide.
    CoincidentCentres(String),
    /// `TFT_ERR_BAD_THRESHOLD`: robust threshold <= 0, NaN or Inf.
    BadThreshold(String),
    /// `TFT_ERR_BAD_CONFIDENCE`: robust confidence outside (0, 1).
    BadConfidence(String),
    /// `TFT_ERR_NO_GOOD_SAMPLE`: no robust model (every sample was
    /// degenerate, or no model had enough inliers for the final solve).
    NoGoodSample(String),
    /// `TFT_ERR_OUT_OF_RANGE`: a coordinate beyond +-1e100 pixels.
    OutOfRange(String),
    /// `TFT_ERR_AT_INFINITY`: the quantity asked for (an epipole, a 3D
    /// point) is at infinity, so it has no covariance in pixels or
    /// coordinates.
    AtInfinity(String),
    /// `TFT_ERR_UNSUPPORTED`: not in this build (the minimal core of the
    /// C library leaves the feature out).
    Unsupported(String),
    /// A status code this version of the crate does not know.
    Unknown(i32, String),
}

/// `std::result::Result` with this crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// The C status code (`TFT_ERR_*`).
    pub fn code(&self) -> i32 {
        match self {
            Error::InvalidArgument(_) => sys::TFT_ERR_INVALID_ARGUMENT,
            Error::NonFinite(_) => sys::TFT_ERR_NONFINITE,
            Error::ZeroLength(_) => sys::TFT_ERR_ZERO_LENGTH,
            Error::TooFew(_) => sys::TFT_ERR_TOO_FEW,
            Error::Coincident(_) => sys::TFT_ERR_COINCIDENT,
            Error::Collinear(_) => sys::TFT_ERR_COLLINEAR,
            Error::Degenerate(_) => sys::TFT_ERR_DEGENERATE,
            Error::NoConvergence(_) => sys::TFT_ERR_NO_CONVERGENCE,
            Error::NoMem(_) => sys::TFT_ERR_NOMEM,
            Error::Lapack(_) => sys::TFT_ERR_LAPACK,
            Error::Misuse(_) => sys::TFT_ERR_MISUSE,
            Error::NotSolved(_) => sys::TFT_ERR_NOT_SOLVED,
            Error::Parse(_) => sys::TFT_ERR_PARSE,
            Error::Planar(_) => sys::TFT_ERR_PLANAR,
            Error::Concurrent(_) => sys::TFT_ERR_CONCURRENT,
            Error::CoincidentCentres(_) => sys::TFT_ERR_COINCIDENT_CENTRES,
            Error::BadThreshold(_) => sys::TFT_ERR_BAD_THRESHOLD,
            Error::BadConfidence(_) => sys::TFT_ERR_BAD_CONFIDENCE,
            Error::NoGoodSample(_) => sys::TFT_ERR_NO_GOOD_SAMPLE,
            Error::OutOfRange(_) => sys::TFT_ERR_OUT_OF_RANGE,
            Error::AtInfinity(_) => sys::TFT_ERR_AT_INFINITY,
            Error::Unsupported(_) => sys::TFT_ERR_UNSUPPORTED,
            Error::Unknown(code, _) => *code,
        }
    }

    /// The message (the library's own text where it gave one).
    pub fn message(&self) -> &str {
        match self {
            Error::InvalidArgument(m)
            | Error::NonFinite(m)
            | Error::ZeroLength(m)
            | Error::TooFew(m)
            | Error::Coincident(m)
            | Error::Collinear(m)
            | Error::Degenerate(m)
            | Error::NoConvergence(m)
            | Error::NoMem(m)
            | Error::Lapack(m)
            | Error::Misuse(m)
            | Error::NotSolved(m)
            | Error::Parse(m)
            | Error::Planar(m)
            | Error::Concurrent(m)
            | Error::CoincidentCentres(m)
            | Error::BadThreshold(m)
            | Error::BadConfidence(m)
            | Error::NoGoodSample(m)
            | Error::OutOfRange(m)
            | Error::AtInfinity(m)
            | Error::Unsupported(m)
            | Error::Unknown(_, m) => m,
        }
    }

    /// The code of this error's family (`tft_status_base`). Later codes
    /// refine earlier ones: `Planar`, `Concurrent`, `CoincidentCentres` and
    /// `NoGoodSample` belong to `TFT_ERR_DEGENERATE`; `BadThreshold`,
    /// `BadConfidence` and `OutOfRange` to `TFT_ERR_INVALID_ARGUMENT`;
    /// every other code (also `AtInfinity`) is its own family. The library decides, so a code
    /// newer than this crate gets its family too.
    pub fn base_code(&self) -> i32 {
        // SAFETY: a pure function of its argument.
        unsafe { sys::tft_status_base(self.code()) }
    }

    /// This error as its family, with the same message: for example
    /// `Error::Planar(m).family()` is `Error::Degenerate(m)`, so that
    /// `matches!(e.family(), Error::Degenerate(_))` covers every named
    /// degeneracy, and `Error::InvalidArgument(_)` every bad value.
    pub fn family(&self) -> Error {
        Error::from_code(self.base_code(), self.message())
    }

    /// Whether the tensor, the cameras or a robust model could not be
    /// determined: the family `TFT_ERR_DEGENERATE`.
    pub fn is_degenerate(&self) -> bool {
        self.base_code() == sys::TFT_ERR_DEGENERATE
    }

    /// The error for a non-zero status code with the given message.
    pub fn from_code(code: i32, message: impl Into<String>) -> Error {
        let m = message.into();
        match code {
            sys::TFT_ERR_INVALID_ARGUMENT => Error::InvalidArgument(m),
            sys::TFT_ERR_NONFINITE => Error::NonFinite(m),
            sys::TFT_ERR_ZERO_LENGTH => Error::ZeroLength(m),
            sys::TFT_ERR_TOO_FEW => Error::TooFew(m),
            sys::TFT_ERR_COINCIDENT => Error::Coincident(m),
            sys::TFT_ERR_COLLINEAR => Error::Collinear(m),
            sys::TFT_ERR_DEGENERATE => Error::Degenerate(m),
            sys::TFT_ERR_NO_CONVERGENCE => Error::NoConvergence(m),
            sys::TFT_ERR_NOMEM => Error::NoMem(m),
            sys::TFT_ERR_LAPACK => Error::Lapack(m),
            sys::TFT_ERR_MISUSE => Error::Misuse(m),
            sys::TFT_ERR_NOT_SOLVED => Error::NotSolved(m),
            sys::TFT_ERR_PARSE => Error::Parse(m),
            sys::TFT_ERR_PLANAR => Error::Planar(m),
            sys::TFT_ERR_CONCURRENT => Error::Concurrent(m),
            sys::TFT_ERR_COINCIDENT_CENTRES => Error::CoincidentCentres(m),
            sys::TFT_ERR_BAD_THRESHOLD => Error::BadThreshold(m),
            sys::TFT_ERR_BAD_CONFIDENCE => Error::BadConfidence(m),
            sys::TFT_ERR_NO_GOOD_SAMPLE => Error::NoGoodSample(m),
            sys::TFT_ERR_OUT_OF_RANGE => Error::OutOfRange(m),
            sys::TFT_ERR_AT_INFINITY => Error::AtInfinity(m),
            sys::TFT_ERR_UNSUPPORTED => Error::Unsupported(m),
            other => Error::Unknown(other, m),
        }
    }

    /// An invalid-argument error raised by the wrapper itself.
    pub(crate) fn invalid(what: impl fmt::Display) -> Error {
        Error::InvalidArgument(format!(
            "{}: {}",
            strerror(sys::TFT_ERR_INVALID_ARGUMENT),
            what
        ))
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.message())
    }
}

impl std::error::Error for Error {}

/// English description of a status code (`tft_strerror`).
pub fn strerror(code: i32) -> &'static str {
    // SAFETY: tft_strerror never returns NULL; the text has static storage.
    unsafe { c_str_static(sys::tft_strerror(code as c_int)) }
}

/// A NUL-terminated string of static storage as &str (lossy: "?" if not UTF-8).
///
/// # Safety
/// `p` must be NULL or point to a NUL-terminated string that lives forever.
pub(crate) unsafe fn c_str_static(p: *const std::ffi::c_char) -> &'static str {
    if p.is_null() {
        return "";
    }
    // SAFETY: the caller guarantees a NUL-terminated static string.
    unsafe { CStr::from_ptr(p) }.to_str().unwrap_or("?")
}

/// Ok for TFT_OK, else the error with `tft_strerror(code)` and the context.
pub(crate) fn check_free(code: c_int, context: &str) -> Result<()> {
    if code == sys::TFT_OK {
        return Ok(());
    }
    let text = strerror(code);
    Err(Error::from_code(
        code,
        if context.is_empty() {
            text.to_string()
        } else {
            format!("{text} ({context})")
        },
    ))
}
