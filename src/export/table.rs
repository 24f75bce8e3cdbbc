//! CSV tables through the `csv` crate: one header line and one line per
//! record, `\n`-terminated, fields quoted only where a comma, quote or line
//! break inside them needs it (the numbers and names the analyses write
//! never do, so the files read as plain comma-separated numbers). The
//! caller formats each field, so every column keeps its own precision.
//!
//! Every text cell of every CSV the program writes goes through
//! [`neutralise`] (OWASP's CSV injection rule): a spreadsheet would run a
//! cell starting with `=`, `+`, `-`, `@`, a tab or a carriage return as a
//! formula, so such a cell gets a leading `'`. Numbers (`-0.5`, `-1e-3`)
//! are not text and stay as written; the JSON beside a CSV keeps the text.

use std::borrow::Cow;

/// `cell` as a CSV may hold it: a text starting with `=`, `+`, `-`, `@`,
/// a tab or a carriage return gets a leading `'` so that a spreadsheet
/// shows it instead of evaluating it (OWASP, "CSV Injection"); a cell that
/// reads as a number is left alone.
pub fn neutralise(cell: &str) -> Cow<'_, str> {
    let risky = cell.starts_with(['=', '+', '-', '@', '\t', '\r']);
    if risky && cell.parse::<f64>().is_err() {
        Cow::Owned(format!("'{cell}"))
    } else {
        Cow::Borrowed(cell)
    }
}

/// A CSV text: `header` (comma-separated column names) and `rows`.
pub fn csv_text<I>(header: &str, rows: I) -> String
where
    I: IntoIterator<Item = Vec<String>>,
{
    let mut w = csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .quote_style(csv::QuoteStyle::Necessary)
        .flexible(true)
        .from_writer(Vec::new());
    // Writing into a Vec cannot fail; a failure here is a bug, not an input.
    w.write_record(header.split(',')).expect("CSV into memory");
    for row in rows {
        w.write_record(row.iter().map(|c| neutralise(c).into_owned()))
            .expect("CSV into memory");
    }
    let bytes = w.into_inner().expect("CSV into memory");
    String::from_utf8(bytes).expect("CSV of UTF-8 fields is UTF-8")
}

#[cfg(test)]
mod tests {
    use super::csv_text;

    // RFC 4180 section 2: fields with commas or quotes are enclosed in
    // double quotes, a quote inside doubled; plain fields are not quoted.
    #[test]
    fn plain_fields_stay_bare_and_rfc4180_quotes_the_rest() {
        let s = csv_text(
            "a,b,c",
            [
                vec!["1.5".into(), String::new(), "-2e-3".into()],
                vec!["x,y".into(), "say \"hi\"".into(), "z".into()],
            ],
        );
        assert_eq!(s, "a,b,c\n1.5,,-2e-3\n\"x,y\",\"say \"\"hi\"\"\",z\n");
    }

    // OWASP "CSV Injection": cells starting with = + - @ tab CR are
    // prefixed with a single quote; numbers such as -0.5 are not text.
    #[test]
    fn formula_cells_are_neutralised_and_numbers_kept() {
        use super::neutralise;
        for bad in [
            "=cmd|' /C calc'!A0",
            "@SUM(1+1)",
            "+1+1",
            "-2+3",
            "\tx",
            "\rx",
        ] {
            assert_eq!(neutralise(bad), format!("'{bad}"), "{bad:?}");
        }
        for kept in ["-0.5", "-1e-3", "+2", "seed001", "", "a=b", "-inf"] {
            assert_eq!(neutralise(kept), kept, "{kept:?}");
        }
    }
}
