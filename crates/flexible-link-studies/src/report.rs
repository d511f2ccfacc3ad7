//! What the studies' `write` functions write into: the report's Markdown, the terminal summary,
//! and the CSV files and plots, collected in memory and written out together by
//! [`Report::save`]. A study's `write` thus only formats its results; it runs nothing and
//! touches no file.

use crate::output::{transpose, write_csv, Table};
use crate::plot::{self, Panel};
use std::path::Path;

/// A file the report will write beside `report.md`.
enum File {
    /// A CSV file: a header and rows.
    Csv {
        name: String,
        header: Vec<String>,
        rows: Vec<Vec<f64>>,
    },
    /// A PNG plot of panels stacked vertically, `width` × `height` pixels.
    Plot {
        name: String,
        panels: Vec<Panel>,
        width: u32,
        height: u32,
    },
}

/// The report being written: Markdown (`write!` appends to it), the summary, the files.
#[derive(Default)]
pub struct Report {
    markdown: String,
    summary: String,
    files: Vec<File>,
}

impl std::fmt::Write for Report {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        self.markdown.push_str(s);
        Ok(())
    }
}

impl Report {
    /// An empty report.
    pub fn new() -> Report {
        Report::default()
    }

    /// A table into both the report and the terminal summary (under `title`).
    pub fn table(&mut self, title: &str, t: &Table) {
        let md = t.markdown();
        self.markdown.push_str(&md);
        self.markdown.push('\n');
        self.summary.push_str(&format!("\n{title}\n{md}"));
    }

    /// A CSV file `name` of the given columns (a shorter column is padded with empty cells).
    pub fn csv(&mut self, name: &str, header: &[&str], columns: &[&[f64]]) {
        self.files.push(File::Csv {
            name: name.to_string(),
            header: header.iter().map(|h| h.to_string()).collect(),
            rows: transpose(columns),
        });
    }

    /// A PNG plot `name` of `panels`.
    pub fn plot(&mut self, name: &str, panels: Vec<Panel>, width: u32, height: u32) {
        self.files.push(File::Plot {
            name: name.to_string(),
            panels,
            width,
            height,
        });
    }

    /// The Markdown so far.
    #[cfg(test)]
    pub fn markdown(&self) -> &str {
        &self.markdown
    }

    /// The terminal summary: every table with its title.
    pub fn summary(&self) -> &str {
        &self.summary
    }

    /// Writes the CSV files, the plots and `report.md` into `out`.
    pub fn save(&self, out: &Path) -> Result<(), String> {
        for file in &self.files {
            match file {
                File::Csv { name, header, rows } => {
                    let header: Vec<&str> = header.iter().map(String::as_str).collect();
                    write_csv(&out.join(name), &header, rows)?;
                }
                File::Plot {
                    name,
                    panels,
                    width,
                    height,
                } => plot::draw(&out.join(name), panels, *width, *height)?,
            }
        }
        let path = out.join("report.md");
        std::fs::write(&path, &self.markdown)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::fmt::Write as _;

    #[test]
    fn tables_go_to_the_report_and_the_summary_and_files_wait_for_save() {
        let mut r = Report::new();
        let _ = write!(r, "# title\n\n");
        let mut t = Table::new(&["a"]);
        t.row(vec!["1".into()]);
        r.table("the table", &t);
        r.csv("x.csv", &["t", "x"], &[&[0.0, 1.0], &[2.0]]);
        assert_eq!(r.markdown(), "# title\n\n| a |\n|---|\n| 1 |\n\n");
        assert_eq!(r.summary(), "\nthe table\n| a |\n|---|\n| 1 |\n");
        let dir = std::env::temp_dir().join(format!("report-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        assert!(!dir.join("x.csv").exists());
        r.save(&dir).unwrap();
        assert_eq!(
            std::fs::read_to_string(dir.join("x.csv")).unwrap(),
            "t,x\n0e0,2e0\n1e0,\n"
        );
        assert_eq!(
            std::fs::read_to_string(dir.join("report.md")).unwrap(),
            r.markdown()
        );
        let _ = std::fs::remove_dir_all(dir);
    }
}
