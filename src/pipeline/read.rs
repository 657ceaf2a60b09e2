//! Reading one input file: only regular files (a FIFO, a device or a socket is refused before
//! it is opened for reading, so nothing hangs or fills memory), at most a stated size (checked
//! before reading, and again while reading, in case the file grows), valid UTF-8 (an invalid
//! byte is located by line and column). A UTF-8 byte order mark is dropped. Every file the
//! library or the command line reads goes through [`read_input`].

use crate::model::InputError;
use std::io::Read;
use std::path::Path;

/// Largest design, rules or trains file, bytes (8 MiB): a hundred times the largest design
/// in the examples, and small enough that parsing never takes much memory.
pub const MAX_YAML_BYTES: u64 = 8 << 20;
/// Largest measured record (`identify`, measurement histories), bytes (32 MiB): over a
/// million samples; parsing takes about 13 bytes of memory per byte of CSV.
pub const MAX_RECORD_BYTES: u64 = 32 << 20;
/// Largest baseline (a `check --format json` result), bytes (32 MiB).
pub const MAX_JSON_BYTES: u64 = 32 << 20;

/// Longest message about a record that could not be parsed, characters: what it quotes from
/// the file (the header's column names, a cell) is cut there, so an error shows a short
/// excerpt, never a file's line whole.
pub const MAX_PARSE_MESSAGE_CHARS: usize = 200;

/// The message of a record that could not be parsed, cut at [`MAX_PARSE_MESSAGE_CHARS`] and
/// made safe for a terminal.
pub fn parse_message(e: &dyn std::fmt::Display) -> String {
    crate::sanitize::excerpt(&e.to_string(), MAX_PARSE_MESSAGE_CHARS)
}

/// Reads a design, rules or trains file (at most [`MAX_YAML_BYTES`]).
pub fn read_text(path: &Path) -> Result<String, InputError> {
    read_input(path, MAX_YAML_BYTES)
}

/// Reads an input file of at most `max` bytes; see the module notes.
pub fn read_input(path: &Path, max: u64) -> Result<String, InputError> {
    let file = path.display().to_string();
    let fail = |reason: String| InputError::Read {
        file: crate::sanitize::terminal(&file).into_owned(),
        reason,
    };
    let meta = std::fs::metadata(path).map_err(|e| fail(e.to_string()))?;
    if !meta.is_file() {
        return Err(fail(format!(
            "it is {}; inputs are read only from regular files",
            kind_of(&meta)
        )));
    }
    if meta.len() > max {
        return Err(fail(too_large(meta.len(), max)));
    }
    let f = std::fs::File::open(path).map_err(|e| fail(e.to_string()))?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    f.take(max + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| fail(e.to_string()))?;
    if bytes.len() as u64 > max {
        return Err(fail(too_large(bytes.len() as u64, max)));
    }
    decode(&file, bytes)
}

fn too_large(len: u64, max: u64) -> String {
    format!(
        "it is larger than {} MiB ({len} bytes or more); guideway reads inputs of at most {max} bytes",
        max >> 20
    )
}

#[cfg(unix)]
fn kind_of(meta: &std::fs::Metadata) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    let t = meta.file_type();
    if t.is_dir() {
        "a folder"
    } else if t.is_fifo() {
        "a FIFO (named pipe)"
    } else if t.is_char_device() || t.is_block_device() {
        "a device"
    } else if t.is_socket() {
        "a socket"
    } else {
        "not a regular file"
    }
}

#[cfg(not(unix))]
fn kind_of(meta: &std::fs::Metadata) -> &'static str {
    if meta.is_dir() {
        "a folder"
    } else {
        "not a regular file"
    }
}

/// UTF-8 text without a byte order mark, or the line and column of the first invalid byte.
fn decode(file: &str, mut bytes: Vec<u8>) -> Result<String, InputError> {
    if bytes.starts_with(b"\xEF\xBB\xBF") {
        bytes.drain(..3);
    }
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let good = &e.as_bytes()[..at];
        let line = good.iter().filter(|&&b| b == b'\n').count() as u64 + 1;
        let start = good.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
        let column = String::from_utf8_lossy(&good[start..]).chars().count() as u64 + 1;
        InputError::Syntax {
            file: crate::sanitize::terminal(file).into_owned(),
            line,
            column,
            path: String::new(),
            message: format!(
                "the file is not valid UTF-8 text (byte 0x{:02X} at byte offset {at})",
                e.as_bytes()[at]
            ),
            kind: crate::model::error::FileKind::Unknown,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn invalid_utf8_is_located() {
        let e = decode("d.yaml", b"a: 1\nbc: \xFF\n".to_vec()).unwrap_err();
        let InputError::Syntax { line, column, .. } = e else {
            panic!("{e}")
        };
        assert_eq!((line, column), (2, 5));
    }

    #[test]
    fn a_bom_is_dropped_and_sizes_are_bounded() {
        assert_eq!(decode("x", b"\xEF\xBB\xBFt,y".to_vec()).unwrap(), "t,y");
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("big.csv");
        std::fs::write(&p, vec![b'1'; 101]).unwrap();
        assert!(
            read_input(&p, 100)
                .unwrap_err()
                .to_string()
                .contains("larger than")
        );
        assert!(read_input(&p, 101).is_ok());
        assert!(
            read_input(d.path(), 100)
                .unwrap_err()
                .to_string()
                .contains("a folder")
        );
    }
}
