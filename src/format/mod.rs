//! Renderings of check and sweep results, and of the envelope along the deck, as text for
//! terminals and machines: plain text, JSON, JUnit XML, Markdown and CSV. Pure functions from
//! results to strings.

pub mod baseline;
pub mod cells;
pub mod changes;
pub mod compare;
pub mod csv;
pub mod deck;
pub mod deck_table;
pub mod document;
pub mod junit;
pub mod markdown;
pub mod row;
pub mod text;

pub use document::{CheckDocument, DOCUMENT_VERSION};
