//! Input errors: where in which file, which field, what was found and what was expected.

use std::fmt;

/// One thing wrong with one field of an input file.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldError {
    /// Field path such as `bridge.spans[1]`.
    pub path: String,
    /// 1-based line; 0 when the location is not known.
    pub line: u64,
    /// 1-based column; 0 when the location is not known.
    pub column: u64,
    /// What is wrong, including what was found.
    pub message: String,
    /// What would have been accepted.
    pub expected: Option<String>,
}

/// Why an input file (design, rules, trains) could not be used.
#[derive(Debug, thiserror::Error)]
pub enum InputError {
    #[error("{file}: cannot read the file: {reason}")]
    Read { file: String, reason: String },
    #[error("{file}:{line}:{column}: {}{message}", if path.is_empty() { String::new() } else { format!("{path}: ") })]
    Syntax {
        file: String,
        line: u64,
        column: u64,
        /// Field path reconstructed from the indentation of the lines above (may be empty).
        path: String,
        message: String,
        /// What kind of file it is, for the hint that says where its fields are described.
        kind: FileKind,
    },
    #[error("{}", render_fields(file, errors))]
    Invalid {
        file: String,
        errors: Vec<FieldError>,
    },
}

/// The kinds of input file whose fields are described in different places: a design (and
/// its variants and trains files) in `guideway schema`, a rules file in `rules/README.md`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FileKind {
    #[default]
    Design,
    Rules,
    /// Not yet known as either (a file that is not UTF-8 text).
    Unknown,
}

fn render_fields(file: &str, errors: &[FieldError]) -> String {
    let mut out = String::new();
    for (i, e) in errors.iter().enumerate() {
        if i > 0 {
            out.push('\n');
        }
        out.push_str(&e.render(file));
    }
    out
}

impl FieldError {
    /// `file:line:column: path: message` with an `expected:` hint line when there is one.
    pub fn render(&self, file: &str) -> String {
        let place = if self.line > 0 {
            format!("{file}:{}:{}", self.line, self.column)
        } else {
            file.to_string()
        };
        let mut s = format!("{place}: {}: {}", self.path, self.message);
        if let Some(x) = &self.expected {
            s.push_str(&format!("\n  expected: {x}"));
        }
        s
    }
}

impl InputError {
    /// The file the error is about.
    pub fn file(&self) -> &str {
        match self {
            InputError::Read { file, .. }
            | InputError::Syntax { file, .. }
            | InputError::Invalid { file, .. } => file,
        }
    }

    /// Turns a YAML deserialization error into a located syntax error. serde-saphyr puts the
    /// location in the error; its rendered message may repeat a snippet, which we keep to the
    /// first line so that our own `file:line:column:` prefix stays the one place of truth.
    pub fn from_yaml(file: &str, text: &str, err: &serde_saphyr::Error) -> Self {
        let (line, column) = err
            .location()
            .map(|l| (l.line(), l.column()))
            .unwrap_or((0, 0));
        let msg = err.to_string();
        let first = msg.lines().next().unwrap_or("invalid YAML").trim();
        // The parser's advice for several documents names a function, not a fix.
        let several = "the file holds several YAML documents (separated by `---`); \
                       a design, rules or trains file is one document";
        let first = if first.contains("from_str_multiple") {
            several
        } else {
            first
        };
        let first = strip_location_prefix(first);
        InputError::Syntax {
            file: file.to_string(),
            line,
            column,
            path: if first.starts_with("missing field") {
                // The location is the start of the mapping that lacks the field: the field
                // belongs to that mapping's parent path.
                parent_path(&key_path_at(text, line as usize), line, column)
            } else {
                key_path_at(text, line as usize)
            },
            message: strip_location_suffix(first),
            kind: FileKind::Design,
        }
    }

    /// The same error, said to be about a file of `kind`.
    pub fn of_kind(self, kind: FileKind) -> Self {
        match self {
            InputError::Syntax {
                file,
                line,
                column,
                path,
                message,
                ..
            } => InputError::Syntax {
                file,
                line,
                column,
                path,
                message,
                kind,
            },
            other => other,
        }
    }
}

/// serde-saphyr starts some messages with "error: line L column C: ".
fn strip_location_prefix(msg: &str) -> &str {
    let m = msg.strip_prefix("error: ").unwrap_or(msg);
    if m.starts_with("line ")
        && let Some(i) = m.find(": ")
    {
        return &m[i + 2..];
    }
    m
}

/// The dotted key path of the block-mapping key on 1-based `line`, from the indentation of the
/// lines above it (`bridge.damping`). Flow mappings and list items are not resolved: the path
/// then ends at the enclosing block key.
pub fn key_path_at(text: &str, line: usize) -> String {
    let lines: Vec<&str> = text.lines().collect();
    if line == 0 || line > lines.len() {
        return String::new();
    }
    let key_of = |l: &str| -> Option<(usize, String)> {
        let t = l.trim_start();
        if t.is_empty() || t.starts_with('#') {
            return None;
        }
        let mut indent = l.len() - t.len();
        // A list item's keys stand at the column after "- ".
        let t = match t.strip_prefix("- ") {
            Some(rest) => {
                indent += 2;
                rest
            }
            None => t,
        };
        let colon = t.find(':')?;
        let key = t[..colon].trim();
        if key.is_empty() || key.contains([' ', '{', '[', '"', '\'']) {
            return None;
        }
        Some((indent, key.to_string()))
    };
    let mut path = vec![];
    let mut limit = usize::MAX;
    for l in lines[..line].iter().rev() {
        if let Some((indent, key)) = key_of(l)
            && indent < limit
        {
            path.push(key);
            limit = indent;
            if indent == 0 {
                break;
            }
        }
    }
    path.reverse();
    path.join(".")
}

/// The parent of a dotted path; the top level of the file is named as such.
fn parent_path(path: &str, line: u64, column: u64) -> String {
    if line <= 1 && column <= 1 {
        return "(top level)".into();
    }
    match path.rfind('.') {
        Some(i) => path[..i].to_string(),
        None => "(top level)".into(),
    }
}

/// serde-saphyr appends " at line L column C" to some messages; we print the location ourselves.
fn strip_location_suffix(msg: &str) -> String {
    // Its duplicate-key message ends with advice for programmers, not for engineers.
    let msg = msg.split(", set DuplicateKeyPolicy").next().unwrap_or(msg);
    if let Some(i) = msg.rfind(" at line ") {
        msg[..i].to_string()
    } else {
        msg.to_string()
    }
}

/// Collects field errors while a file is validated, so the user sees all of them at once.
#[derive(Debug, Default)]
pub struct Errors {
    pub list: Vec<FieldError>,
}

impl Errors {
    pub fn push(
        &mut self,
        path: impl fmt::Display,
        loc: &serde_saphyr::Location,
        message: impl Into<String>,
        expected: Option<String>,
    ) {
        self.list.push(FieldError {
            path: path.to_string(),
            line: loc.line(),
            column: loc.column(),
            message: message.into(),
            expected,
        });
    }

    pub fn is_empty(&self) -> bool {
        self.list.is_empty()
    }
}
