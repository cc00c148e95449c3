//! Why a command failed, and the exit code each reason gives (the binary
//! maps them); below every command and the input reader.

/// Why a command failed: bad input (exit 2) or an internal failure (exit 1).
pub enum Failure {
    /// The user's input is wrong; the message names the field.
    Input(String),
    /// Something inside failed.
    Internal(String),
    /// Reading or writing a file or a stream failed (exit 1); the message
    /// names the path.
    Io(String),
}

impl From<steadfast::Error> for Failure {
    fn from(e: steadfast::Error) -> Self {
        Failure::Input(e.to_string())
    }
}
