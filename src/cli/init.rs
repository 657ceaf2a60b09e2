//! `guideway init`: writes a commented starter design file.

use super::args::InitArgs;
use super::{CliError, EXIT_PASS, io};

/// The starter file: the paper's double-span beam with the high-speed maglev train, eight
/// forces per section, which passes its own check (a starter that failed would greet a new
/// user with exit 1); its first lines say so, and where the failing N = 4 model is.
pub const STARTER: &str = include_str!("starter.yaml");

pub fn run(a: &InitArgs) -> Result<i32, CliError> {
    if a.file.exists() && !a.force {
        return Err(CliError::Usage {
            message: format!("{} exists already", a.file.display()),
            hint: Some("pass --force to overwrite it, or name another file".into()),
        });
    }
    io::write_atomic(&a.file, STARTER.as_bytes()).map_err(|e| CliError::Write {
        path: a.file.display().to_string(),
        reason: e.to_string(),
    })?;
    let f = a.file.display();
    super::diagnostic(&format!(
        "wrote {f}; check it with `guideway check {f}` (from a clone of guideway: `cargo run -- check {f}`)"
    ));
    Ok(EXIT_PASS)
}
