//! A small table type printed as aligned text or Markdown.

use serde_json::Value;

/// A table of strings with an optional title and notes; `values` keeps the
/// typed cells given to [`Table::push`] (numbers are right-aligned in Markdown).
#[derive(Clone, Debug, Default)]
pub struct Table {
    pub title: String,
    pub headers: Vec<String>,
    pub rows: Vec<Vec<String>>,
    /// Typed cells for JSON (same shape as `rows`).
    pub values: Vec<Vec<Value>>,
    /// Lines printed under the table.
    pub notes: Vec<String>,
}

/// One table cell: its text and its JSON value.
pub struct Cell {
    pub text: String,
    pub value: Value,
}

impl From<&str> for Cell {
    fn from(s: &str) -> Cell {
        Cell {
            text: s.to_string(),
            value: Value::String(s.to_string()),
        }
    }
}

impl From<String> for Cell {
    fn from(s: String) -> Cell {
        Cell {
            value: Value::String(s.clone()),
            text: s,
        }
    }
}

impl From<usize> for Cell {
    fn from(n: usize) -> Cell {
        Cell {
            text: n.to_string(),
            value: Value::from(n),
        }
    }
}

impl From<bool> for Cell {
    fn from(b: bool) -> Cell {
        Cell {
            text: if b { "yes" } else { "no" }.to_string(),
            value: Value::Bool(b),
        }
    }
}

/// A number shown with `digits` significant digits.
pub fn num(x: f64, digits: usize) -> Cell {
    Cell {
        text: fmt_sig(x, digits),
        value: json_f64(x),
    }
}

/// A number in scientific notation with `digits` significant digits.
pub fn sci(x: f64, digits: usize) -> Cell {
    Cell {
        text: if x.is_finite() {
            format!("{:.*e}", digits.saturating_sub(1), x)
        } else {
            x.to_string()
        },
        value: json_f64(x),
    }
}

/// JSON value of a float: non-finite values become null (JSON has no NaN).
pub fn json_f64(x: f64) -> Value {
    serde_json::Number::from_f64(x)
        .map(Value::Number)
        .unwrap_or(Value::Null)
}

/// `x` with `digits` significant digits, in fixed or scientific notation.
pub fn fmt_sig(x: f64, digits: usize) -> String {
    if !x.is_finite() {
        return x.to_string();
    }
    if x == 0.0 {
        return "0".into();
    }
    let digits = digits.max(1);
    let mag = x.abs().log10().floor() as i32;
    if (-4..6).contains(&mag) {
        let decimals = (digits as i32 - 1 - mag).max(0) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{:.*e}", digits - 1, x)
    }
}

impl Table {
    pub fn new(title: impl Into<String>, headers: &[&str]) -> Table {
        Table {
            title: title.into(),
            headers: headers.iter().map(|h| h.to_string()).collect(),
            ..Default::default()
        }
    }

    pub fn push(&mut self, cells: Vec<Cell>) {
        debug_assert_eq!(cells.len(), self.headers.len(), "row width of table {}", self.title);
        let (t, v): (Vec<_>, Vec<_>) = cells.into_iter().map(|c| (c.text, c.value)).unzip();
        self.rows.push(t);
        self.values.push(v);
    }

    pub fn note(&mut self, n: impl Into<String>) {
        self.notes.push(n.into());
    }

    /// Markdown: `### title`, a pipe table (numbers right-aligned), notes as a paragraph.
    pub fn to_markdown(&self) -> String {
        let mut s = String::new();
        if !self.title.is_empty() {
            s += &format!("### {}\n\n", self.title);
        }
        let esc = |c: &str| c.replace('|', "\\|");
        s += &format!(
            "| {} |\n",
            self.headers.iter().map(|h| esc(h)).collect::<Vec<_>>().join(" | ")
        );
        let numeric: Vec<bool> = (0..self.headers.len())
            .map(|j| {
                self.values
                    .iter()
                    .all(|r| matches!(r.get(j), Some(Value::Number(_)) | Some(Value::Null)))
                    && !self.values.is_empty()
            })
            .collect();
        s += &format!(
            "|{}|\n",
            numeric
                .iter()
                .map(|&n| if n { "---:" } else { ":---" })
                .collect::<Vec<_>>()
                .join("|")
        );
        for r in &self.rows {
            s += &format!("| {} |\n", r.iter().map(|c| esc(c)).collect::<Vec<_>>().join(" | "));
        }
        if !self.notes.is_empty() {
            s += "\n";
            for n in &self.notes {
                s += &format!("{n}\n");
            }
        }
        s
    }

    /// Plain text with aligned columns.
    pub fn to_text(&self) -> String {
        let ncol = self.headers.len();
        let mut w: Vec<usize> = self.headers.iter().map(|h| h.chars().count()).collect();
        for r in &self.rows {
            for (j, c) in r.iter().enumerate().take(ncol) {
                w[j] = w[j].max(c.chars().count());
            }
        }
        let line = |cells: &[String]| {
            cells
                .iter()
                .enumerate()
                .map(|(j, c)| format!("{c:>width$}", width = w[j]))
                .collect::<Vec<_>>()
                .join("  ")
                .trim_end()
                .to_string()
        };
        let mut s = String::new();
        if !self.title.is_empty() {
            s += &format!("{}\n", self.title);
        }
        s += &line(&self.headers);
        s += "\n";
        s += &"-".repeat(w.iter().sum::<usize>() + 2 * ncol.saturating_sub(1));
        s += "\n";
        for r in &self.rows {
            s += &line(r);
            s += "\n";
        }
        for n in &self.notes {
            s += &format!("{n}\n");
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Table {
        let mut t = Table::new("T", &["model", "e", "flag"]);
        t.push(vec!["linear".into(), num(0.123456, 3), true.into()]);
        t.push(vec!["a|b".into(), num(f64::NAN, 3), false.into()]);
        t.note("note 1");
        t
    }

    #[test]
    fn markdown_shape() {
        let md = sample().to_markdown();
        let lines: Vec<&str> = md.lines().collect();
        assert_eq!(lines[0], "### T");
        assert_eq!(lines[2], "| model | e | flag |");
        assert_eq!(lines[3], "|:---|---:|:---|");
        assert_eq!(lines[4], "| linear | 0.123 | yes |");
        assert!(md.contains("a\\|b"));
        assert!(md.ends_with("note 1\n"));
    }

    #[test]
    fn typed_values_keep_numbers_and_null_nan() {
        let t = sample();
        assert_eq!(t.values[0][1], serde_json::json!(0.123456));
        assert!(t.values[1][1].is_null());
        assert_eq!(t.values[0][2], serde_json::json!(true));
    }

    #[test]
    fn text_is_aligned() {
        let t = sample().to_text();
        let lines: Vec<&str> = t.lines().collect();
        // header, rule, rows: columns right-aligned to the widest cell
        assert_eq!(lines[1], " model      e  flag");
        assert_eq!(lines[3], "linear  0.123   yes");
        assert_eq!(lines[4], "   a|b    NaN    no");
    }

    #[test]
    fn significant_digits() {
        assert_eq!(fmt_sig(0.5, 3), "0.500");
        assert_eq!(fmt_sig(3.21807, 6), "3.21807");
        assert_eq!(fmt_sig(1.5e-7, 3), "1.50e-7");
        assert_eq!(fmt_sig(123456789.0, 3), "1.23e8");
        assert_eq!(fmt_sig(0.0, 3), "0");
    }
}
