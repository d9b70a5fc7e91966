//! `traxsim`: see `traxsim --help` and docs/traxsim.md.
//!
//! Exit codes: 0 success; 1 a bad input file or a kernel fault; 2 a bad command line (every
//! option is checked before any file is read); 130 interrupted by Ctrl-C.

fn main() {
    let args = match traxsim::cli::parse_from(std::env::args_os()) {
        Ok(a) => a,
        Err(e) => e.exit(),
    };
    if let Err(e) = args.validate() {
        eprintln!("error: {e}\n\nFor more information, try '--help'.");
        std::process::exit(traxsim::cli::USAGE_EXIT);
    }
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
