//! `isect`: the command line. Subcommands translate arguments and call the library; they hold
//! no algorithm.

/// `writeln!` into a `String` (which cannot fail).
macro_rules! outln {
    ($buf:expr, $($arg:tt)*) => {{
        use std::fmt::Write as _;
        let _ = writeln!($buf, $($arg)*);
    }};
}

/// Writes and clears `text` on stdout. A closed pipe (`isect demo | head`) ends the output
/// quietly instead of panicking as `println!` would.
pub(crate) fn emit(text: &mut String) -> Result<(), String> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let r = out.write_all(text.as_bytes()).and_then(|_| out.flush());
    text.clear();
    match r {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(0),
        Err(e) => Err(format!("writing to stdout: {e}")),
    }
}

mod bounds;
mod demo;
mod render;

use std::process::ExitCode;

const USAGE: &str = "\
isect — geometric intersection tests of RTR4 chapter 22

USAGE:
    isect demo [--n N] [--seed S]   run every query family on a generated scene and print a
                                    table of answers, agreement with the exact method, ns/test
    isect bounds MESH [--png OUT.png] [--show aabb,sphere,obb,hull] [--rotations N]
                                    every bounding volume of a mesh file (AABB, k-DOPs,
                                    spheres, hull, OBBs): volume, area, ratio to the tightest
                                    of its kind, ms and ns/vertex; --png draws the mesh with
                                    the chosen volumes (sphere:METHOD, obb:METHOD select one)
    isect help                      this text
";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(msg) => {
            eprintln!("isect: {msg}");
            ExitCode::from(2)
        }
    }
}

fn run(args: &[String]) -> Result<(), String> {
    match args.first().map(String::as_str) {
        None | Some("demo") => {
            let opts = demo::Options::parse(args.get(1..).unwrap_or(&[]))?;
            demo::run(&opts)
        }
        Some("bounds") => {
            let opts = bounds::Options::parse(args.get(1..).unwrap_or(&[]))?;
            bounds::run(&opts)
        }
        Some("help" | "--help" | "-h") => {
            let mut text = USAGE.to_string();
            emit(&mut text)
        }
        Some(other) => Err(format!("unknown command `{other}`\n\n{USAGE}")),
    }
}
