//! Safe Rust interface to libtrifocal: Hartley's "Lines and Points in Three
//! Views and the Trifocal Tensor" (IJCV 1997) for any mix of point and line
//! correspondences in three views.
//!
//! ```no_run
//! use trifocal::{Problem, ResidualKind};
//!
//! # fn main() -> Result<(), trifocal::Error> {
//! let mut p = Problem::new()?;
//! p.add_text(std::fs::read_to_string("scene.txt").unwrap())?;
//! let linear = p.solve()?;                  // tensor, cameras, structure
//! let info = p.refine()?;                   // Levenberg-Marquardt
//! let refined = p.residuals(ResidualKind::Refined)?;
//! println!("linear {:?}, refined {:?} after {} iterations",
//!          linear.residuals_linear, refined, info.iterations);
//! # Ok(()) }
//! ```
//!
//! Conventions are the library's: pixel coordinates, row-major matrices,
//! cameras `[f64; 12]` (3x4), the tensor `[f64; 27]` with
//! `T[9*i + 3*j + k] = T_i^{jk}`, unit norm and largest entry positive,
//! `P1 = [I | 0]`.
//!
//! Errors: every fallible call returns [`Result`] with an [`Error`] that
//! names the C status code and carries the library's message. Wrong shapes
//! are either impossible (fixed-size arrays such as `&[[f64; 6]]`) or
//! reported as [`Error::InvalidArgument`] (flat slices); NaN/Inf inputs as
//! [`Error::NonFinite`]. [`Error::family`] maps the refined codes to the
//! families the library defines (`tft_status_base`): every named
//! degeneracy is a [`Error::Degenerate`], every bad value an
//! [`Error::InvalidArgument`]. A [`Problem`] frees its handle on drop, so a freed
//! handle cannot be used. `Problem` is `Send`, not `Sync`: one handle per
//! thread.
//!
//! After a refinement, [`Problem::covariance`] and [`Problem::covariances`]
//! give the first-order covariances of the estimate (tensor, epipoles,
//! cameras, points; [`Error::AtInfinity`] for an epipole or a point at
//! infinity) and [`Problem::transfer_point_cov`] a transferred point with
//! its covariance.
//!
//! Options are typed ([`Setting`]) or named as in the library's own table
//! ([`Problem::set_option_by_name`], [`option_table`]): names, ranges,
//! defaults and help all come from the library.
//!
//! The raw declarations are in the `trifocal-sys` crate, re-exported as
//! [`sys`].
#![deny(unsafe_op_in_unsafe_fn)]

mod error;
mod free;
mod options;
mod problem;
mod table;

pub use error::{strerror, Error, Result};
pub use free::{
    abi_version, epipoles_from_tensor, fundamental_from_tensor, tensor_from_cameras,
    tensor_transform, transfer_line, transfer_point, version, version_number,
};
pub use options::{
    CameraMethod, CovarianceKind, Diagnostic, EpipoleMethod, Loss, OptionKey, ResidualKind,
    Sampler, Setting, Termination, Work,
};
pub use problem::{
    workspace_size, Covariance, Diagnostics, Inliers, Problem, RefineInfo, Residuals, RobustInfo,
    Solution,
};
pub use table::{option_table, OptionInfo, OptionType};
pub use trifocal_sys as sys;
