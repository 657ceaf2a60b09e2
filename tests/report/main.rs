//! Reports: the HTML and PDF rendering of a report view, and `guideway report` and
//! `guideway compare --html --pdf` end to end. One test binary: the crate is linked once.

#[path = "../support/mod.rs"]
mod support;

mod browser;
mod cli;
mod compare;
mod figures;
mod girder_row;
mod html;
mod pdf;
mod trains_measured;
mod view;
mod workbook;
mod working;
