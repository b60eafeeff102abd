//! Why a report could not be rendered.

use thiserror::Error;

/// A rendering failure (a bug if it happens: rendering writes to memory only).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ReportError {
    /// plotters failed to draw a plot.
    #[error("cannot draw the plot {plot}: {message}")]
    Plot {
        /// Which plot.
        plot: String,
        /// plotters' message.
        message: String,
    },
    /// A value could not be turned into JSON.
    #[error("cannot write {what} as JSON: {message}")]
    Json {
        /// What.
        what: String,
        /// serde_json's message.
        message: String,
    },
}
