//! `cricket`: the one user-facing command. Every subcommand lives in `cricket_nodes::cli`.
fn main() -> std::process::ExitCode {
    cricket_nodes::cli::main()
}
