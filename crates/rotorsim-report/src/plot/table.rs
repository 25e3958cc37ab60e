//! A CSV table read by column name: what `rotorsim plot` knows of a run folder is the header
//! of its files, not the library's record types, so folders written by other models (extra
//! probe columns, no torsion) and by older or newer versions plot alike.

use std::path::Path;

/// Columns of numbers by name; a field that is not a number is NaN.
#[derive(Debug, Clone, Default)]
pub struct Table {
    names: Vec<String>,
    columns: Vec<Vec<f64>>,
    /// Text fields of non-numeric columns (for example `whirl`), by column.
    text: Vec<Vec<String>>,
}

impl Table {
    /// Parses CSV text with a header row.
    pub fn parse(text: &str) -> Result<Self, String> {
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header = lines.next().ok_or("empty file (no header row)")?;
        let names: Vec<String> = header.split(',').map(|h| h.trim().to_string()).collect();
        let mut columns = vec![Vec::new(); names.len()];
        let mut text_cols = vec![Vec::new(); names.len()];
        for (row, line) in lines.enumerate() {
            let fields: Vec<&str> = line.split(',').collect();
            if fields.len() != names.len() {
                return Err(format!(
                    "row {} has {} fields, the header {}",
                    row + 2,
                    fields.len(),
                    names.len()
                ));
            }
            for (k, f) in fields.iter().enumerate() {
                let f = f.trim();
                columns[k].push(f.parse::<f64>().unwrap_or(f64::NAN));
                text_cols[k].push(f.to_string());
            }
        }
        Ok(Self {
            names,
            columns,
            text: text_cols,
        })
    }

    /// Reads and parses `path`.
    pub fn read(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Self::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// The column `name`, if the file has it.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }

    /// The text of column `name`, if the file has it.
    pub fn text(&self, name: &str) -> Option<&[String]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.text[i].as_slice())
    }

    /// The column names, in file order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }
}

#[cfg(test)]
mod tests {
    use super::Table;

    #[test]
    fn columns_are_found_by_name_whatever_their_order() {
        let t = Table::parse("y_m,t_s,whirl\n2,0.5,forward\n3,1.0,backward\n").expect("parses");
        assert_eq!(t.rows(), 2);
        assert_eq!(t.column("t_s"), Some(&[0.5, 1.0][..]));
        assert!(t.column("psi_rad").is_none());
        assert_eq!(t.text("whirl").map(|w| w[1].as_str()), Some("backward"));
        assert!(Table::parse("a,b\n1\n").is_err());
    }
}
