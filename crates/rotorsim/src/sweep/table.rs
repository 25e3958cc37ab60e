//! The result table: typed columns, one row per run, written as CSV and Parquet.

use super::SweepError;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A column's type (Parquet: INT64, DOUBLE, UTF8 BYTE_ARRAY, BOOLEAN; every column optional).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ColumnType {
    /// 64-bit integer.
    Int,
    /// 64-bit float.
    Float,
    /// UTF-8 text.
    Text,
    /// Boolean.
    Bool,
}

/// A column: name and type.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ColumnSpec {
    /// Column name.
    pub name: String,
    /// Column type.
    pub kind: ColumnType,
}

/// One value of the table; `Null` where a run has none (no contact, a case that failed).
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// No value.
    Null,
    /// Integer.
    Int(i64),
    /// Float (finite).
    Float(f64),
    /// Text.
    Text(String),
    /// Boolean.
    Bool(bool),
}

/// A table: columns and rows of cells, each row as long as the columns.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// The columns.
    pub columns: Vec<ColumnSpec>,
    /// The rows.
    pub rows: Vec<Vec<Cell>>,
}

impl Table {
    /// The index of column `name`.
    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c.name == name)
    }

    /// The table as CSV: a header of column names, one line per row, floats in the shortest
    /// form that reads back to the same number, empty fields for `Null`.
    pub fn to_csv(&self) -> String {
        let mut out = String::new();
        let header: Vec<String> = self.columns.iter().map(|c| quote(&c.name)).collect();
        out.push_str(&header.join(","));
        out.push('\n');
        for row in &self.rows {
            for (i, cell) in row.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                match cell {
                    Cell::Null => {}
                    Cell::Int(v) => out.push_str(&v.to_string()),
                    Cell::Float(v) => out.push_str(ryu::Buffer::new().format(*v)),
                    Cell::Text(s) => out.push_str(&quote(s)),
                    Cell::Bool(b) => out.push_str(if *b { "true" } else { "false" }),
                }
            }
            out.push('\n');
        }
        out
    }

    /// Reads CSV written by [`Table::to_csv`] with the given columns; `file` names it in
    /// messages. The header must name exactly these columns.
    pub fn from_csv(text: &str, columns: &[ColumnSpec], file: &str) -> Result<Self, SweepError> {
        let bad = |line: usize, message: String| SweepError::Table {
            file: file.into(),
            message: format!("line {line}: {message}"),
        };
        let records = split_csv(text).map_err(|m| bad(0, m))?;
        let mut lines = records.into_iter();
        let header = lines.next().ok_or_else(|| bad(1, "empty file".into()))?;
        let names: Vec<&str> = columns.iter().map(|c| c.name.as_str()).collect();
        if header != names {
            return Err(bad(
                1,
                format!("the header is {header:?}, expected {names:?}"),
            ));
        }
        let mut rows = Vec::new();
        for (n, fields) in lines.enumerate() {
            if fields.len() != columns.len() {
                return Err(bad(
                    n + 2,
                    format!("{} fields, expected {}", fields.len(), columns.len()),
                ));
            }
            let row = fields
                .iter()
                .zip(columns)
                .map(|(f, c)| {
                    parse_cell(f, c.kind).map_err(|m| bad(n + 2, format!("{}: {m}", c.name)))
                })
                .collect::<Result<Vec<_>, _>>()?;
            rows.push(row);
        }
        Ok(Self {
            columns: columns.to_vec(),
            rows,
        })
    }

    /// The table as a Parquet file (one row group, uncompressed, typed optional columns).
    pub fn to_parquet(&self) -> Result<Vec<u8>, SweepError> {
        parquet_io::write(self).map_err(|e| SweepError::Table {
            file: "sweep.parquet".into(),
            message: e.to_string(),
        })
    }

    /// Reads a Parquet file written by [`Table::to_parquet`].
    pub fn from_parquet(path: &Path) -> Result<Self, SweepError> {
        parquet_io::read(path).map_err(|e| SweepError::Table {
            file: path.display().to_string(),
            message: e.to_string(),
        })
    }
}

/// A CSV field, quoted when it holds a comma, a quote, a line break or surrounding space.
fn quote(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) || s.trim() != s || s.is_empty() {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// A field that was quoted keeps its quotes here, so that an empty text (`""`) differs
/// from a missing value (nothing).
fn split_csv(text: &str) -> Result<Vec<Vec<String>>, String> {
    let mut records = Vec::new();
    let mut fields = Vec::new();
    let mut field = String::new();
    let mut chars = text.chars().peekable();
    let mut quoted = false;
    let mut at_start = true;
    while let Some(c) = chars.next() {
        if quoted {
            if c == '"' {
                if chars.peek() == Some(&'"') {
                    chars.next();
                    field.push('"');
                } else {
                    quoted = false;
                    field.push('"');
                }
            } else {
                field.push(c);
            }
            continue;
        }
        match c {
            '"' if at_start => {
                quoted = true;
                field.push('"');
            }
            ',' => {
                fields.push(std::mem::take(&mut field));
                at_start = true;
                continue;
            }
            '\n' => {
                fields.push(std::mem::take(&mut field));
                records.push(std::mem::take(&mut fields));
                at_start = true;
                continue;
            }
            '\r' => {}
            _ => field.push(c),
        }
        at_start = false;
    }
    if quoted {
        return Err("a quoted field is not closed".into());
    }
    if !field.is_empty() || !fields.is_empty() {
        fields.push(field);
        records.push(fields);
    }
    // Header names are compared without their quotes.
    if let Some(header) = records.first_mut() {
        for name in header.iter_mut() {
            *name = unquote(name).unwrap_or_else(|| name.clone());
        }
    }
    Ok(records)
}

fn unquote(field: &str) -> Option<String> {
    let inner = field.strip_prefix('"')?.strip_suffix('"')?;
    Some(inner.to_string())
}

fn parse_cell(field: &str, kind: ColumnType) -> Result<Cell, String> {
    if field.is_empty() {
        return Ok(Cell::Null);
    }
    let text = unquote(field).unwrap_or_else(|| field.to_string());
    match kind {
        ColumnType::Text => Ok(Cell::Text(text)),
        ColumnType::Int => text
            .parse()
            .map(Cell::Int)
            .map_err(|_| format!("`{text}` is not an integer")),
        ColumnType::Float => text
            .parse()
            .map(Cell::Float)
            .map_err(|_| format!("`{text}` is not a number")),
        ColumnType::Bool => match text.as_str() {
            "true" => Ok(Cell::Bool(true)),
            "false" => Ok(Cell::Bool(false)),
            _ => Err(format!("`{text}` is not true or false")),
        },
    }
}

mod parquet_io {
    use super::{Cell, ColumnType, Table};
    use parquet::basic::{LogicalType, Repetition, Type as Physical};
    use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DoubleType, Int64Type};
    use parquet::errors::{ParquetError, Result};
    use parquet::file::properties::WriterProperties;
    use parquet::file::reader::{FileReader, SerializedFileReader};
    use parquet::file::writer::SerializedFileWriter;
    use parquet::record::Field;
    use parquet::schema::types::Type;
    use std::sync::Arc;

    pub(super) fn write(table: &Table) -> Result<Vec<u8>> {
        let fields = table
            .columns
            .iter()
            .map(|c| {
                let (physical, logical) = match c.kind {
                    ColumnType::Int => (Physical::INT64, None),
                    ColumnType::Float => (Physical::DOUBLE, None),
                    ColumnType::Text => (Physical::BYTE_ARRAY, Some(LogicalType::String)),
                    ColumnType::Bool => (Physical::BOOLEAN, None),
                };
                Type::primitive_type_builder(&c.name, physical)
                    .with_repetition(Repetition::OPTIONAL)
                    .with_logical_type(logical)
                    .build()
                    .map(Arc::new)
            })
            .collect::<Result<Vec<_>>>()?;
        let schema = Arc::new(
            Type::group_type_builder("sweep")
                .with_fields(fields)
                .build()?,
        );
        let props = Arc::new(
            WriterProperties::builder()
                .set_created_by(format!("rotorsim {}", crate::VERSION))
                .build(),
        );
        let mut writer = SerializedFileWriter::new(Vec::new(), schema, props)?;
        let mut group = writer.next_row_group()?;
        let mut index = 0;
        while let Some(mut column) = group.next_column()? {
            let kind = table.columns[index].kind;
            let cells: Vec<&Cell> = table.rows.iter().map(|r| &r[index]).collect();
            let levels: Vec<i16> = cells
                .iter()
                .map(|c| i16::from(!matches!(c, Cell::Null)))
                .collect();
            match kind {
                ColumnType::Int => {
                    let v: Vec<i64> = cells
                        .iter()
                        .filter_map(|c| match c {
                            Cell::Int(x) => Some(*x),
                            _ => None,
                        })
                        .collect();
                    column
                        .typed::<Int64Type>()
                        .write_batch(&v, Some(&levels), None)?;
                }
                ColumnType::Float => {
                    let v: Vec<f64> = cells
                        .iter()
                        .filter_map(|c| match c {
                            Cell::Float(x) => Some(*x),
                            _ => None,
                        })
                        .collect();
                    column
                        .typed::<DoubleType>()
                        .write_batch(&v, Some(&levels), None)?;
                }
                ColumnType::Text => {
                    let v: Vec<ByteArray> = cells
                        .iter()
                        .filter_map(|c| match c {
                            Cell::Text(s) => Some(ByteArray::from(s.as_str())),
                            _ => None,
                        })
                        .collect();
                    column
                        .typed::<ByteArrayType>()
                        .write_batch(&v, Some(&levels), None)?;
                }
                ColumnType::Bool => {
                    let v: Vec<bool> = cells
                        .iter()
                        .filter_map(|c| match c {
                            Cell::Bool(b) => Some(*b),
                            _ => None,
                        })
                        .collect();
                    column
                        .typed::<BoolType>()
                        .write_batch(&v, Some(&levels), None)?;
                }
            }
            column.close()?;
            index += 1;
        }
        group.close()?;
        writer.into_inner()
    }

    pub(super) fn read(path: &std::path::Path) -> Result<Table> {
        let file = std::fs::File::open(path).map_err(|e| ParquetError::General(e.to_string()))?;
        let reader = SerializedFileReader::new(file)?;
        let schema = reader.metadata().file_metadata().schema_descr_ptr();
        let columns = schema
            .columns()
            .iter()
            .map(|c| {
                let kind = match c.physical_type() {
                    Physical::INT64 => ColumnType::Int,
                    Physical::DOUBLE => ColumnType::Float,
                    Physical::BOOLEAN => ColumnType::Bool,
                    _ => ColumnType::Text,
                };
                super::ColumnSpec {
                    name: c.name().to_string(),
                    kind,
                }
            })
            .collect();
        let mut rows = Vec::new();
        for row in reader.get_row_iter(None)? {
            let cells = row?
                .get_column_iter()
                .map(|(_, field)| match field {
                    Field::Null => Cell::Null,
                    Field::Long(v) => Cell::Int(*v),
                    Field::Double(v) => Cell::Float(*v),
                    Field::Bool(v) => Cell::Bool(*v),
                    Field::Str(s) => Cell::Text(s.clone()),
                    other => Cell::Text(other.to_string()),
                })
                .collect();
            rows.push(cells);
        }
        Ok(Table { columns, rows })
    }
}
