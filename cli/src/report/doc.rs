//! The report document: Markdown text, tables and SVG figures written into one folder.

use super::plot::{render_svg, Plot};
use crate::table::Table;
use std::path::{Path, PathBuf};

/// A Markdown document being assembled in `dir` (figures are written as they are added).
pub struct Doc {
    dir: PathBuf,
    md: String,
    figures: Vec<String>,
    figure_count: usize,
    table_count: usize,
    findings: Vec<String>,
}

/// Where [`Doc::summary_here`] puts the summary of findings.
const SUMMARY_MARK: &str = "<!-- demcontact summary -->";

impl Doc {
    /// Creates `dir` (and parents) if missing.
    pub fn new(dir: &Path) -> Result<Doc, String> {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create --out folder {}: {e}", dir.display()))?;
        Ok(Doc {
            dir: dir.to_path_buf(),
            md: String::new(),
            figures: Vec::new(),
            figure_count: 0,
            table_count: 0,
            findings: Vec::new(),
        })
    }

    pub fn heading(&mut self, level: usize, text: &str) {
        self.md += &format!("{} {text}\n\n", "#".repeat(level.clamp(1, 6)));
    }

    pub fn para(&mut self, text: &str) {
        self.md += text.trim();
        self.md += "\n\n";
    }

    /// A numbered table; its title becomes "Table N. title".
    pub fn table(&mut self, table: &Table) {
        self.table_count += 1;
        let mut t = table.clone();
        t.title = format!("Table {}. {}", self.table_count, table.title);
        self.md += &t.to_markdown();
        self.md += "\n";
    }

    /// Writes the plots as `file` (SVG, `columns` panels per row) and links it with a
    /// numbered caption.
    pub fn figure(
        &mut self,
        file: &str,
        caption: &str,
        plots: &[Plot],
        columns: usize,
        panel: (u32, u32),
    ) -> Result<(), String> {
        render_svg(&self.dir.join(file), plots, columns, panel)?;
        self.figure_count += 1;
        self.md += &format!(
            "![Figure {n}]({file})\n\n*Figure {n}. {caption}*\n\n",
            n = self.figure_count
        );
        self.figures.push(file.to_string());
        Ok(())
    }

    /// Marks where the summary of findings goes (filled in by [`Doc::finish`]).
    pub fn summary_here(&mut self) {
        self.md += SUMMARY_MARK;
        self.md += "\n\n";
    }

    /// A key finding for the summary at the top (one bullet).
    pub fn finding(&mut self, text: impl Into<String>) {
        self.findings.push(text.into());
    }

    /// Number of tables written so far (the last table's number).
    pub fn tables_written(&self) -> usize {
        self.table_count
    }

    /// Files of the figures written so far.
    pub fn figures(&self) -> &[String] {
        &self.figures
    }

    /// Writes `report.md` and returns its path.
    pub fn finish(self) -> Result<PathBuf, String> {
        let path = self.dir.join("report.md");
        let summary = if self.findings.is_empty() {
            String::new()
        } else {
            let bullets: Vec<String> = self.findings.iter().map(|f| format!("- {f}")).collect();
            format!("## Summary\n\n{}", bullets.join("\n"))
        };
        let md = self.md.replacen(SUMMARY_MARK, &summary, 1);
        std::fs::write(&path, md).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        Ok(path)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_is_filled_in_and_tables_numbered() {
        let dir = std::env::temp_dir().join(format!("demcontact-doc-{}", std::process::id()));
        let mut d = Doc::new(&dir).unwrap();
        d.heading(1, "T");
        d.summary_here();
        d.para("body");
        let mut t = Table::new("first", &["a"]);
        t.push(vec!["x".into()]);
        d.table(&t);
        d.table(&t);
        d.finding("one");
        d.finding("two");
        let md = std::fs::read_to_string(d.finish().unwrap()).unwrap();
        assert!(md.starts_with("# T\n\n## Summary\n\n- one\n- two\n\nbody"), "{md}");
        assert!(md.contains("### Table 1. first") && md.contains("### Table 2. first"));
        assert!(!md.contains(SUMMARY_MARK));
        let _ = std::fs::remove_dir_all(dir);
    }
}
