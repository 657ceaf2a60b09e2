//! The results workbook: the report's tables (the checks, the maxima per train, the envelope
//! at the named speeds and at every analysed speed) as an `.xlsx` file, one sheet per table,
//! written with `rust_xlsxwriter`. Numbers are written as numbers, at full precision, with the
//! unit in the column header; names and labels as text (never as formulas). Reads only the
//! view model; writes no file (the caller writes the bytes, as for the other outputs).
//!
//! The bytes depend only on the view: the document's creation date is the report date, so
//! the same inputs give the same workbook.

use rust_xlsxwriter::{DocProperties, ExcelDateTime, Format, Workbook, Worksheet, XlsxError};

use super::error::ReportError;
use super::view::{ReportView, SpeedRow, TablePeak};

/// Sheet names, in order (Excel allows at most 31 characters and no `[]:*?/\`).
pub const SHEETS: [&str; 4] = ["Checks", "Maxima per train", "Key speeds", "All speeds"];

/// The quantities of the results tables: header name and unit.
const QUANTITIES: [(&str, &str); 3] = [
    ("DAF", "-"),
    ("max dynamic deflection", "mm"),
    ("max acceleration", "m/s²"),
];

/// One cell: a number, a text or nothing.
enum Cell<'a> {
    Number(f64),
    Text(&'a str),
    Empty,
}

fn xlsx_err(e: XlsxError) -> ReportError {
    ReportError::Workbook {
        message: e.to_string(),
    }
}

/// Writes a header row and the rows below it; the header row is bold and frozen.
fn table(ws: &mut Worksheet, headers: &[String], rows: &[Vec<Cell>]) -> Result<(), XlsxError> {
    let bold = Format::new().set_bold();
    for (c, h) in headers.iter().enumerate() {
        ws.write_string_with_format(0, c as u16, h, &bold)?;
        // Wide enough for the header; numbers at full precision fit in 12 characters.
        ws.set_column_width(c as u16, (h.chars().count() as f64 + 2.0).max(12.0))?;
    }
    for (r, row) in rows.iter().enumerate() {
        let r = r as u32 + 1;
        for (c, cell) in row.iter().enumerate() {
            let c = c as u16;
            match cell {
                // Non-finite numbers have no cell type in a workbook: left empty.
                Cell::Number(x) if x.is_finite() => {
                    ws.write_number(r, c, *x)?;
                }
                Cell::Text(s) => {
                    ws.write_string(r, c, *s)?;
                }
                _ => {}
            }
        }
    }
    ws.set_freeze_panes(1, 0)?;
    Ok(())
}

/// Value, speed, point and train of a table peak (empty cells when there is none).
fn peak_cells<'a>(p: &'a Option<TablePeak>, with_speed: bool) -> Vec<Cell<'a>> {
    match p {
        Some(p) => {
            let mut v = vec![Cell::Number(p.value)];
            if with_speed {
                v.push(Cell::Number(p.speed_kmh));
            }
            v.push(Cell::Text(&p.point));
            if !with_speed {
                v.push(Cell::Text(&p.train));
            }
            v
        }
        None => (0..3).map(|_| Cell::Empty).collect(),
    }
}

fn speed_rows<'a>(rows: &'a [SpeedRow], labelled: bool) -> Vec<Vec<Cell<'a>>> {
    rows.iter()
        .map(|r| {
            let mut v = vec![];
            if labelled {
                v.push(Cell::Text(&r.label));
                v.push(Cell::Number(r.speed_kmh));
            }
            v.push(match r.analysed_kmh {
                Some(x) => Cell::Number(x),
                None => Cell::Text(&r.analysed_text),
            });
            for p in [&r.daf, &r.deflection_mm, &r.acceleration_m_s2] {
                v.extend(peak_cells(p, false));
            }
            v
        })
        .collect()
}

fn speed_headers(labelled: bool) -> Vec<String> {
    let mut h: Vec<String> = vec![];
    if labelled {
        h.push("speed named".into());
        h.push("speed (km/h)".into());
        h.push("analysed at (km/h)".into());
    } else {
        h.push("speed (km/h)".into());
    }
    for (q, unit) in QUANTITIES {
        h.push(format!("{q} ({unit})"));
        h.push(format!("{q}: point"));
        h.push(format!("{q}: train"));
    }
    h
}

/// The workbook of `view`'s tables, as the bytes of an `.xlsx` file.
pub fn render(view: &ReportView) -> Result<Vec<u8>, ReportError> {
    let mut wb = Workbook::new();
    let mut props = DocProperties::new()
        .set_title(format!("{}: results tables", view.cover.project))
        .set_comment(format!("guideway {}", view.cover.guideway_version));
    if let Some(date) = report_date(&view.cover.date) {
        props = props.set_creation_datetime(&date);
    }
    wb.set_properties(&props);

    let checks: Vec<Vec<Cell>> = view
        .checks
        .iter()
        .map(|c| {
            vec![
                Cell::Text(&c.code),
                Cell::Text(&c.title),
                Cell::Text(&c.clause),
                Cell::Number(c.value),
                Cell::Number(c.limit),
                Cell::Text(if c.unit.is_empty() { "-" } else { &c.unit }),
                Cell::Number(c.utilization),
                Cell::Text(c.status.label()),
                Cell::Text(&c.governing),
            ]
        })
        .collect();
    let headers: Vec<String> = [
        "code",
        "check",
        "clause",
        "value (unit)",
        "limit (unit)",
        "unit",
        "utilization (-)",
        "status",
        "governing case",
    ]
    .map(String::from)
    .to_vec();
    table(
        wb.add_worksheet().set_name(SHEETS[0]).map_err(xlsx_err)?,
        &headers,
        &checks,
    )
    .map_err(xlsx_err)?;

    let t = &view.tables;
    let mut headers: Vec<String> = vec!["train".into()];
    for (q, unit) in QUANTITIES {
        headers.push(format!("{q} ({unit})"));
        headers.push(format!("{q}: speed (km/h)"));
        headers.push(format!("{q}: point"));
    }
    let trains: Vec<Vec<Cell>> = t
        .trains
        .iter()
        .map(|r| {
            let mut v = vec![Cell::Text(&r.train)];
            for p in [&r.daf, &r.deflection_mm, &r.acceleration_m_s2] {
                v.extend(peak_cells(p, true));
            }
            v
        })
        .collect();
    table(
        wb.add_worksheet().set_name(SHEETS[1]).map_err(xlsx_err)?,
        &headers,
        &trains,
    )
    .map_err(xlsx_err)?;
    table(
        wb.add_worksheet().set_name(SHEETS[2]).map_err(xlsx_err)?,
        &speed_headers(true),
        &speed_rows(&t.key_speeds, true),
    )
    .map_err(xlsx_err)?;
    table(
        wb.add_worksheet().set_name(SHEETS[3]).map_err(xlsx_err)?,
        &speed_headers(false),
        &speed_rows(&t.speeds, false),
    )
    .map_err(xlsx_err)?;
    wb.save_to_buffer().map_err(xlsx_err)
}

/// The report date (YYYY-MM-DD) as a workbook date; `None` if it does not parse.
fn report_date(date: &str) -> Option<ExcelDateTime> {
    let mut it = date.splitn(3, '-');
    let y = it.next()?.parse().ok()?;
    let m = it.next()?.parse().ok()?;
    let d = it.next()?.parse().ok()?;
    ExcelDateTime::from_ymd(y, m, d).ok()
}
