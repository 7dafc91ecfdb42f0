//! The crate's one error type and its `Result` alias.
//!
//! Every public entry checks its inputs and returns [`Error`] instead of panicking; the
//! bindings turn it into a JS `Error` carrying [`Error::to_string`](ToString::to_string), and the CLI prints that
//! string as the single stderr line. Input errors (exit code 2 in the CLI) are every variant
//! but [`Error::Internal`] (exit code 1).

/// Everything that can go wrong in geophase.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum Error {
    /// A data file could not be parsed. `line` is 1-based where the format has lines
    /// (CSV), or the record index for JSON-based formats.
    #[error("{file}{}: {message}", line.map(|l| format!(":{l}")).unwrap_or_default())]
    Parse {
        file: String,
        line: Option<usize>,
        message: String,
    },
    /// A data file parsed, but its content cannot be analysed (too few points, all frames
    /// missing, ...).
    #[error("{file}: {message}")]
    Data { file: String, message: String },
    /// A file holds something other than midline text (empty, an image, binary data, ...);
    /// `what` says what it is, from its bytes.
    #[error("{file} is {what}, not a midline file")]
    NotMidline { file: String, what: String },
    /// A file would make a reader hold more than its limit
    /// ([`crate::kinematics::midline::limits`]): `what` says what is too large and the limit.
    #[error("{file}{}: {what}", line.map(|l| format!(":{l}")).unwrap_or_default())]
    TooLarge {
        file: String,
        line: Option<usize>,
        what: String,
    },
    /// A parameter is out of its domain (negative drag, zero grid, ...).
    #[error("invalid parameter `{name}`: {message}")]
    Parameter { name: String, message: String },
    /// A gait leaves the grid on which a height function was sampled.
    #[error("gait leaves the height-function grid: {0}")]
    OutOfGrid(String),
    /// A numerical failure that should not happen for valid input.
    #[error("internal error: {0}")]
    Internal(String),
}

impl Error {
    /// Shorthand for [`Error::Parameter`].
    pub fn param(name: &str, message: impl Into<String>) -> Self {
        Error::Parameter {
            name: name.to_string(),
            message: message.into(),
        }
    }

    /// True for errors caused by the caller's input (CLI exit code 2).
    pub fn is_input_error(&self) -> bool {
        !matches!(self, Error::Internal(_))
    }
}

/// `Result` with [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// Checks that `value` is finite and strictly positive.
pub fn require_positive(name: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::param(
            name,
            format!("must be a finite number > 0, got {value}"),
        ))
    }
}

/// Checks that `value` is finite and ≥ 0.
pub fn require_non_negative(name: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::param(
            name,
            format!("must be a finite number >= 0, got {value}"),
        ))
    }
}

/// Checks that `value` is finite.
pub fn require_finite(name: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::param(
            name,
            format!("must be a finite number, got {value}"),
        ))
    }
}

/// Checks that an integer lies in `lo..=hi`.
pub fn require_range(name: &str, value: usize, lo: usize, hi: usize) -> Result<usize> {
    if (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(Error::param(
            name,
            format!("must be in {lo}..={hi}, got {value}"),
        ))
    }
}

/// The names of an option's choices for a message: `a, b or c`.
pub fn alternatives(names: &[&str]) -> String {
    match names.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
        Some((last, _)) => last.to_string(),
        None => String::new(),
    }
}
