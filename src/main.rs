fn main() {
    let cli = bevelforge::cli::parse_args();
    match bevelforge::cli::run(cli) {
        Ok(msg) => print!("{msg}"),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(e.exit_code());
        }
    }
}
