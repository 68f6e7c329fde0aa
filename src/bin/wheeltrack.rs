//! The `wheeltrack` command-line tool: studies (CSV + SVG), FMU packaging,
//! benchmark and variable listing.

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "wheeltrack", version, about = "Railway wheel-rail-track vertical dynamics with out-of-round wheels")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Package the FMI 2.0 Co-Simulation FMU.
    Fmu {
        /// Where to write the FMU.
        #[arg(long, default_value = "fmu/WheelTrack.fmu")]
        out: PathBuf,
        /// The built shared library (default: libwheeltrack.so next to this executable).
        #[arg(long)]
        library: Option<PathBuf>,
    },
}

fn library_next_to_exe() -> PathBuf {
    let exe = std::env::current_exe().unwrap_or_else(|_| PathBuf::from("wheeltrack"));
    exe.parent().map(|d| d.join("libwheeltrack.so")).unwrap_or_else(|| PathBuf::from("libwheeltrack.so"))
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Fmu { out, library } => {
            let library = library.unwrap_or_else(library_next_to_exe);
            wheeltrack::fmi2::package::write_fmu(&out, &library).map(|()| println!("wrote {}", out.display()))
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
