//! `traxsim`: see `traxsim --help` and docs/traxsim.md.
//!
//! Exit codes: 0 success; 1 a bad input file or a kernel fault; 2 a bad command line (every
//! option is checked before any file is read); 3 --stop-cycle reached with threads still
//! running (outputs written); 130 interrupted by Ctrl-C, 143 by SIGTERM (outputs written).

fn main() {
    traxsim::host_time::return_freed_memory();
    let argv: Vec<String> = std::env::args_os().map(|a| a.to_string_lossy().into_owned()).collect();
    if let Some(sweep) = traxsim::sweep::detect(&argv) {
        traxsim::interrupt::install();
        std::process::exit(traxsim::sweep::run(&sweep));
    }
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
        let msg = msg.trim_end();
        // every diagnostic starts with `error` (codespan's `error[E..]:` included) or `warning:`
        if msg.starts_with("error") { eprintln!("{msg}") } else { eprintln!("error: {msg}") }
        std::process::exit(1);
    }
    if traxsim::interrupt::requested() {
        // the partial results are written; say it was not a complete run
        std::process::exit(traxsim::interrupt::exit_code());
    }
    if traxsim::run::stopped_with_threads_running() {
        std::process::exit(traxsim::run::STOP_CYCLE_EXIT);
    }
}
