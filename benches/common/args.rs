//! The benches' `--name value` options: a missing or unparsable value is an error that names
//! the option (exit status 2), never a silent default.

use std::str::FromStr;

/// The value after `name` on the command line, or `default` when `name` is absent.
pub fn arg<T: FromStr>(name: &str, default: T) -> T {
    let args: Vec<String> = std::env::args().collect();
    let Some(i) = args.iter().position(|a| a == name) else {
        return default;
    };
    match args.get(i + 1) {
        Some(v) => v.parse().unwrap_or_else(|_| {
            eprintln!("bench: {name}: `{v}` is not a valid value");
            std::process::exit(2);
        }),
        None => {
            eprintln!("bench: {name} needs a value after it");
            std::process::exit(2);
        }
    }
}
