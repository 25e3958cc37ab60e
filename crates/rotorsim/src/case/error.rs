//! Errors in case files and overrides.

/// A case that cannot be run, with where and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CaseError {
    /// The file could not be read.
    #[error("{file}: cannot read: {reason}")]
    Read {
        /// The file.
        file: String,
        /// Why.
        reason: String,
    },
    /// The text is not a valid case (TOML syntax, unknown key, wrong type, duplicate key).
    #[error("{file}: {message}")]
    Parse {
        /// The file (or `built-in case`).
        file: String,
        /// The parser's message, naming the key.
        message: String,
    },
    /// A `--set key=value` override that cannot be applied.
    #[error("--set {assignment}: {reason}")]
    Override {
        /// The override as given.
        assignment: String,
        /// Why it was refused.
        reason: String,
    },
    /// A field whose value is outside what is allowed.
    #[error("{file}: `{field}` = {value}: {allowed}")]
    Invalid {
        /// The file (or `built-in case`).
        file: String,
        /// Dotted key of the field.
        field: String,
        /// The value given.
        value: String,
        /// What is allowed.
        allowed: String,
    },
}
