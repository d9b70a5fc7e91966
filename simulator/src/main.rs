//! `traxsim`: see `traxsim --help` and docs/traxsim.md.

use clap::Parser;

fn main() {
    let args = traxsim::cli::Args::parse();
    traxsim::interrupt::install();
    let result = if args.bench { traxsim::bench::run(args.sim_threads.max(2)) } else { traxsim::run::run(&args) };
    if let Err(msg) = result {
        eprintln!("{}", msg.trim_end());
        std::process::exit(1);
    }
    if traxsim::interrupt::requested() {
        // the partial results are written; say it was not a complete run
        std::process::exit(130);
    }
}
