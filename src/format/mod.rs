//! Renderings of check and sweep results as text for terminals and machines: plain text,
//! JSON, JUnit XML, Markdown and CSV. Pure functions from results to strings.

pub mod baseline;
pub mod cells;
pub mod changes;
pub mod compare;
pub mod csv;
pub mod deck;
pub mod document;
pub mod junit;
pub mod markdown;
pub mod row;
pub mod text;

pub use document::{CheckDocument, DOCUMENT_VERSION};
