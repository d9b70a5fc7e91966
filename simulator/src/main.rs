//! `traxsim`: see `traxsim --help` and docs/traxsim.md.

use clap::Parser;

fn main() {
    let args = traxsim::cli::Args::parse();
    if let Err(msg) = traxsim::run::run(&args) {
        eprintln!("{}", msg.trim_end());
        std::process::exit(1);
    }
}
