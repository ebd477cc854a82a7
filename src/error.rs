//! One error type for every bad input: a single line that names the field and the problem.

use serde::Serialize;
use std::fmt;
use ts_rs::TS;

/// A user-facing error: one line, naming the file, field or line and what is wrong with it.
///
/// The command line prints it after `error: ` and exits with code 2; the browser throws it as a
/// JavaScript `Error` with the same message and, for a checked number's error, its [`Problem`]
/// code, so that a page in another language can word it (the message itself stays English, as
/// the command line's).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Error {
    message: String,
    kind: Option<Problem>,
}

/// The kinds of a checked number's error, a stable code for each of the message's fixed
/// wordings (`must be between {lo} and {hi} (got {v})`), so that a caller can word the same
/// error in another language from the message's field path and numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, TS)]
#[serde(rename_all = "snake_case")]
pub enum Problem {
    /// `must be a finite number (got V)`.
    NotFinite,
    /// `must be greater than 0 (got V)`.
    NotPositive,
    /// `must be 0 or more (got V)`.
    Negative,
    /// `must be between LO and HI (got V)`.
    OutOfRange,
    /// `must be above OTHER = BOUND (got V)`.
    NotAbove,
    /// `no such parameter`.
    NoSuchParameter,
}

impl Problem {
    /// The code the page looks its wording up by (`out_of_range`).
    pub fn code(self) -> &'static str {
        match self {
            Problem::NotFinite => "not_finite",
            Problem::NotPositive => "not_positive",
            Problem::Negative => "negative",
            Problem::OutOfRange => "out_of_range",
            Problem::NotAbove => "not_above",
            Problem::NoSuchParameter => "no_such_parameter",
        }
    }
}

impl Error {
    /// An error with a free-form message.
    pub fn new(message: impl Into<String>) -> Self {
        Error {
            message: one_line(&message.into()),
            kind: None,
        }
    }

    /// An error about one named field, e.g. `dffp.fr_dist: must be > 0 (got -1)`.
    pub fn field(field: &str, problem: impl fmt::Display) -> Self {
        Error::new(format!("{field}: {problem}"))
    }

    /// An error about one named field with a problem of a known kind, `problem` its words
    /// (the kind's fixed wording with the numbers in): the same message as [`Error::field`],
    /// and the kind's code ([`Error::kind`]).
    pub fn checked(field: &str, kind: Problem, problem: impl fmt::Display) -> Self {
        Error {
            message: one_line(&format!("{field}: {problem}")),
            kind: Some(kind),
        }
    }

    /// The same error with a prefix naming where it came from (a file name, `stdin line 3`).
    pub fn context(self, what: impl fmt::Display) -> Self {
        Error {
            message: format!("{what}: {}", self.message),
            kind: self.kind,
        }
    }

    /// The message, without any `error:` prefix.
    pub fn message(&self) -> &str {
        &self.message
    }

    /// The kind of a checked number's error, or None for any other.
    pub fn kind(&self) -> Option<Problem> {
        self.kind
    }
}

/// Messages from parsers may hold newlines; an error must stay on one line.
fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

/// The result type of every fallible core function.
pub type Result<T> = std::result::Result<T, Error>;

/// Turns a serde path-tracking error into one line naming the JSON path of the bad field.
pub(crate) fn from_serde<E: fmt::Display>(err: serde_path_to_error::Error<E>) -> Error {
    let path = err.path().to_string();
    let inner = err.into_inner().to_string();
    if path.is_empty() || path == "." {
        Error::new(inner)
    } else {
        Error::field(&path, inner)
    }
}

/// Parses JSON text into `T`, with errors that name the field path and the line.
pub fn parse_json<T: serde::de::DeserializeOwned>(text: &str) -> Result<T> {
    let mut de = serde_json::Deserializer::from_str(text);
    let value: T = serde_path_to_error::deserialize(&mut de).map_err(from_serde)?;
    de.end()
        .map_err(|e| Error::new(format!("trailing characters after the JSON value ({e})")))?;
    Ok(value)
}

/// Checks that a number is finite, and returns it.
pub fn finite(field: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::checked(
            field,
            Problem::NotFinite,
            format!("must be a finite number (got {v})"),
        ))
    }
}

/// Checks that a number is finite and strictly positive.
pub(crate) fn positive(field: &str, v: f64) -> Result<f64> {
    finite(field, v)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(Error::checked(
            field,
            Problem::NotPositive,
            format!("must be greater than 0 (got {v})"),
        ))
    }
}

/// Checks that a number is finite and not negative.
pub(crate) fn non_negative(field: &str, v: f64) -> Result<f64> {
    finite(field, v)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(Error::checked(
            field,
            Problem::Negative,
            format!("must be 0 or more (got {v})"),
        ))
    }
}

/// Checks that a number lies in `[lo, hi]`.
pub(crate) fn in_range(field: &str, v: f64, lo: f64, hi: f64) -> Result<f64> {
    finite(field, v)?;
    if (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(Error::checked(
            field,
            Problem::OutOfRange,
            format!("must be between {lo} and {hi} (got {v})"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Params;

    #[test]
    fn a_checked_number_error_carries_its_kind_with_the_same_message() {
        let mut p = Params::default();
        p.dffp.fr_dist = -5.0;
        let e = p.validate().map_err(|e| e.context("params")).unwrap_err();
        assert_eq!(
            e.message(),
            "params: dffp.fr_dist: must be greater than 0 (got -5)"
        );
        assert_eq!(e.kind(), Some(Problem::NotPositive));
        let e = in_range("dffp.dir_ratio", 1.5, 0.0, 1.0).unwrap_err();
        assert_eq!(
            e.message(),
            "dffp.dir_ratio: must be between 0 and 1 (got 1.5)"
        );
        assert_eq!(e.kind().map(Problem::code), Some("out_of_range"));
        let e = Params::default().get("dffp.nope").unwrap_err();
        assert_eq!(
            (e.message(), e.kind()),
            (
                "dffp.nope: no such parameter",
                Some(Problem::NoSuchParameter)
            )
        );
        assert_eq!(
            finite("x", f64::NAN).unwrap_err().kind(),
            Some(Problem::NotFinite)
        );
        assert_eq!(
            non_negative("x", -1.0).unwrap_err().kind(),
            Some(Problem::Negative)
        );
        // A free-form error has no kind: the page shows the core's words as they are.
        assert!(Error::new("trailing characters").kind().is_none());
    }
}
