//! Writers: CSV files and Markdown tables (the report's and the terminal's).

use std::fmt::Write as _;
use std::path::Path;

/// Writes a CSV file: a header line, then one line per row (full precision, `NaN` as empty).
pub fn write_csv(path: &Path, header: &[&str], rows: &[Vec<f64>]) -> Result<(), String> {
    let mut s = header.join(",");
    s.push('\n');
    for row in rows {
        let cells: Vec<String> = row
            .iter()
            .map(|v| {
                if v.is_finite() {
                    format!("{v:e}")
                } else {
                    String::new()
                }
            })
            .collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    std::fs::write(path, s).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Columns as rows: `columns[j][i]` is row i, column j.
pub fn transpose(columns: &[&[f64]]) -> Vec<Vec<f64>> {
    let n = columns.iter().map(|c| c.len()).max().unwrap_or(0);
    (0..n)
        .map(|i| {
            columns
                .iter()
                .map(|c| c.get(i).copied().unwrap_or(f64::NAN))
                .collect()
        })
        .collect()
}

/// A table of text cells, rendered as Markdown (for report.md and the terminal alike).
pub struct Table {
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl Table {
    pub fn new(header: &[&str]) -> Table {
        Table {
            header: header.iter().map(|s| s.to_string()).collect(),
            rows: Vec::new(),
        }
    }

    pub fn row(&mut self, cells: Vec<String>) {
        self.rows.push(cells);
    }

    pub fn markdown(&self) -> String {
        // A `|` inside a cell (|ε|, |E|) would end the cell: Markdown wants it escaped.
        let escape = |cells: &[String]| -> Vec<String> {
            cells.iter().map(|c| c.replace('|', "\\|")).collect()
        };
        let header = escape(&self.header);
        let rows: Vec<Vec<String>> = self.rows.iter().map(|r| escape(r)).collect();
        let widths: Vec<usize> = (0..header.len())
            .map(|j| {
                std::iter::once(&header[j])
                    .chain(rows.iter().filter_map(|r| r.get(j)))
                    .map(|c| c.chars().count())
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let line = |cells: &[String]| {
            let mut s = String::from("|");
            for (j, w) in widths.iter().enumerate() {
                let c = cells.get(j).map(String::as_str).unwrap_or("");
                let pad = w - c.chars().count().min(*w);
                let _ = write!(s, " {c}{} |", " ".repeat(pad));
            }
            s.push('\n');
            s
        };
        let mut s = line(&header);
        s.push('|');
        for w in &widths {
            let _ = write!(s, "{}|", "-".repeat(w + 2));
        }
        s.push('\n');
        for r in &rows {
            s.push_str(&line(r));
        }
        s
    }
}

/// A number with `digits` decimals, or "—" for a missing one.
pub fn fmt(v: f64, digits: usize) -> String {
    if v.is_finite() {
        format!("{v:.digits$}")
    } else {
        "—".into()
    }
}

/// An optional number: "—" for none, `>{limit}` style text given by the caller for the rest.
pub fn fmt_opt(v: Option<f64>, digits: usize, missing: &str) -> String {
    match v {
        Some(v) => fmt(v, digits),
        None => missing.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markdown_table_pads_columns() {
        let mut t = Table::new(&["a", "long"]);
        t.row(vec!["12345".into(), "x".into()]);
        assert_eq!(
            t.markdown(),
            "| a     | long |\n|-------|------|\n| 12345 | x    |\n"
        );
    }

    #[test]
    fn markdown_table_escapes_bars_in_cells() {
        let mut t = Table::new(&["|ε|"]);
        t.row(vec!["x".into()]);
        assert_eq!(t.markdown(), "| \\|ε\\| |\n|-------|\n| x     |\n");
    }

    #[test]
    fn csv_has_header_and_full_precision() {
        let dir = std::env::temp_dir().join(format!("demo-csv-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("t.csv");
        write_csv(&p, &["t", "x"], &transpose(&[&[0.0, 0.001], &[1.5e-4]])).unwrap();
        let s = std::fs::read_to_string(&p).unwrap();
        assert_eq!(s, "t,x\n0e0,1.5e-4\n1e-3,\n");
        let _ = std::fs::remove_dir_all(dir);
    }
}
