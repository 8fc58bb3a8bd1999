//! The library's error type: every failure names what to fix.

use serde_saphyr::Spanned;

/// Where in an input file something was found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Place {
    pub file: String,
    pub line: u32,
    pub column: u32,
}

impl std::fmt::Display for Place {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.line == 0 {
            write!(f, "{}", self.file)
        } else {
            write!(f, "{}:{}:{}", self.file, self.line, self.column)
        }
    }
}

#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The file is not valid YAML, or does not match the schema.
    #[error("{place}: {message}")]
    Syntax { place: Place, message: String },
    /// A value parsed but is physically impossible or inconsistent.
    #[error("{place}: `{field}`: {message}")]
    Invalid {
        place: Place,
        field: String,
        message: String,
    },
    /// A request (command-line option or library argument) that cannot be met.
    #[error("{0}")]
    Request(String),
    /// The model itself failed (e.g. a singular system at some frequency).
    #[error("model: {0}")]
    Model(String),
}

pub type Result<T> = std::result::Result<T, Error>;

/// Names the file being validated, so every error can point into it.
#[derive(Debug, Clone)]
pub struct Source {
    pub file: String,
}

impl Source {
    pub fn new(file: impl Into<String>) -> Self {
        Source { file: file.into() }
    }

    pub fn place_of<T>(&self, s: &Spanned<T>) -> Place {
        Place {
            file: self.file.clone(),
            line: s.referenced.line() as u32,
            column: s.referenced.column() as u32,
        }
    }

    pub fn whole_file(&self) -> Place {
        Place {
            file: self.file.clone(),
            line: 0,
            column: 0,
        }
    }

    pub fn invalid<T>(&self, s: &Spanned<T>, field: &str, message: impl Into<String>) -> Error {
        Error::Invalid {
            place: self.place_of(s),
            field: field.to_string(),
            message: message.into(),
        }
    }

    pub fn invalid_file(&self, field: &str, message: impl Into<String>) -> Error {
        Error::Invalid {
            place: self.whole_file(),
            field: field.to_string(),
            message: message.into(),
        }
    }

    /// Parses YAML text into `T`, turning parser and schema errors into [`Error::Syntax`].
    pub fn parse_yaml<T: serde::de::DeserializeOwned>(&self, text: &str) -> Result<T> {
        serde_saphyr::from_str(text).map_err(|e| {
            let (line, column) = e
                .location()
                .map(|l| (l.line() as u32, l.column() as u32))
                .unwrap_or((0, 0));
            let place = Place {
                file: self.file.clone(),
                line,
                column,
            };
            Error::Syntax {
                place,
                message: first_message_line(&e.to_string()),
            }
        })
    }
}

/// serde-saphyr renders a source snippet after the message; we print our own `file:line:col`,
/// so keep only the message itself.
fn first_message_line(rendered: &str) -> String {
    let msg = rendered.lines().next().unwrap_or("").trim();
    let msg = msg.strip_prefix("error: ").unwrap_or(msg);
    // The location is reported separately; drop serde-saphyr's own "line X column Y: "
    // prefix and a trailing "at line X, column Y".
    let msg = match msg
        .strip_prefix("line ")
        .and_then(|rest| rest.find(": ").map(|i| &rest[i + 2..]))
    {
        Some(rest) if msg.contains(" column ") => rest,
        _ => msg,
    };
    match msg.find(" at line ") {
        Some(i) => msg[..i].to_string(),
        None => msg.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::first_message_line;

    #[test]
    fn location_is_not_repeated_in_the_message() {
        // Regression: "file:4:1: line 4 column 1: unknown field" said the place twice.
        assert_eq!(
            first_message_line(
                "error: line 4 column 1: unknown field `bogus`, expected one of `a`, `b`"
            ),
            "unknown field `bogus`, expected one of `a`, `b`"
        );
        assert_eq!(
            first_message_line("invalid type at line 3, column 2"),
            "invalid type"
        );
    }
}
