//! Solve the bundled demo scene (or a correspondence file), refine, and
//! print the residuals.
//!
//!     cargo run --example demo -- [--hex] [--no-refine] [--set NAME=VALUE]... [FILE]
//!     cargo run --example demo -- --options
//!
//! FILE defaults to bindings/demo_scene.txt. With --hex only the 27 tensor
//! entries of the final solution are printed, one per line, as the 16 hex
//! digits of their IEEE-754 bit patterns (`{:016x}` of `f64::to_bits`), for
//! comparing the bindings bit for bit; --no-refine stops after the linear
//! solution. --set sets a library option by its name in the library's
//! table (`--set camera_method=closed-form`); --options lists them.
use std::error::Error;
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use trifocal::{option_table, OptionType, Problem, ResidualKind};

const USAGE: &str = "usage: demo [--hex] [--no-refine] [--set NAME=VALUE]... [FILE] | --options";

/// The library's option table, one option a line.
fn list_options(out: &mut dyn Write) -> std::io::Result<()> {
    for o in option_table() {
        let values = match o.kind {
            OptionType::Enum => o.value_names().join("|"),
            _ if o.min_or_max => format!("{} or {}", o.min, o.max),
            _ => format!(
                "{}{}, {}]",
                if o.min_excluded { "(" } else { "[" },
                o.min,
                o.max
            ),
        };
        let default = o.value_text(o.default);
        writeln!(
            out,
            "{:<25} {:<29} default {:<9} {}",
            o.name, values, default, o.help
        )?;
    }
    Ok(())
}

fn run(out: &mut dyn Write) -> Result<(), Box<dyn Error>> {
    let mut hex = false;
    let mut refine = true;
    let mut path = None;
    let mut settings = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--hex" => hex = true,
            "--no-refine" => refine = false,
            "--set" => settings.push(args.next().ok_or("--set needs NAME=VALUE")?),
            "--options" => return Ok(list_options(out)?),
            "-h" | "--help" => {
                writeln!(out, "{USAGE}")?;
                return Ok(());
            }
            s if s.starts_with("--") => return Err(format!("unknown option {s}\n{USAGE}").into()),
            s => path = Some(PathBuf::from(s)),
        }
    }
    let path = path.unwrap_or_else(|| {
        let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../demo_scene.txt");
        p.canonicalize().unwrap_or(p)
    });
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;

    let mut p = Problem::new()?;
    for s in &settings {
        let (name, value) = s.split_once('=').ok_or("--set needs NAME=VALUE")?;
        p.set_option_by_name(name, value)?;
    }
    p.add_text(&text)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let linear = p.solve()?;
    let info = if refine { Some(p.refine()?) } else { None };
    let tensor = p.tensor()?;

    if hex {
        for v in tensor {
            writeln!(out, "{:016x}", v.to_bits())?;
        }
        return Ok(());
    }
    writeln!(
        out,
        "libtrifocal {} (Rust binding): {}",
        trifocal::version(),
        path.display()
    )?;
    writeln!(out, "{} points, {} lines", p.point_count(), p.line_count())?;
    let r = linear.residuals_linear;
    writeln!(
        out,
        "linear   residuals: points {:.6} px RMS, lines {:.6} px RMS",
        r.points_rms, r.lines_rms
    )?;
    if let Some(info) = info {
        let r = p.residuals(ResidualKind::Refined)?;
        writeln!(
            out,
            "refined  residuals: points {:.6} px RMS, lines {:.6} px RMS",
            r.points_rms, r.lines_rms
        )?;
        writeln!(
            out,
            "refinement: {} iterations, cost {:.6e} -> {:.6e} px^2, {}",
            info.iterations, info.initial_cost, info.final_cost, info.termination
        )?;
    }
    let (e21, e31) = p.epipoles()?;
    writeln!(
        out,
        "epipoles: e21 = ({:.3}, {:.3}), e31 = ({:.3}, {:.3})",
        e21[0], e21[1], e31[0], e31[1]
    )?;
    Ok(())
}

fn main() -> ExitCode {
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    let result = run(&mut out).and_then(|()| out.flush().map_err(Into::into));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // a closed pipe (demo | head) is not a failure of the demo
            let broken_pipe = e
                .downcast_ref::<std::io::Error>()
                .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe);
            if broken_pipe {
                return ExitCode::SUCCESS;
            }
            eprintln!("demo: {e}");
            ExitCode::FAILURE
        }
    }
}
