fn main() {
    std::process::exit(capstan::cli::run(std::env::args_os()));
}
