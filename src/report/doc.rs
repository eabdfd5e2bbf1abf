//! The report document: Markdown text, tables and SVG figures written into one folder.

use super::plot::{render_svg, Plot};
use crate::cli::table::Table;
use std::path::{Path, PathBuf};

/// A Markdown document being assembled in `dir` (figures are written as they are added).
pub struct Doc {
    dir: PathBuf,
    md: String,
    figures: Vec<String>,
    figure_count: usize,
    table_count: usize,
}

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

    /// Files of the figures written so far.
    pub fn figures(&self) -> &[String] {
        &self.figures
    }

    /// Writes `report.md` and returns its path.
    pub fn finish(self) -> Result<PathBuf, String> {
        let path = self.dir.join("report.md");
        std::fs::write(&path, &self.md).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        Ok(path)
    }
}
