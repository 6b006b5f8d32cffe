//! Tables with named, unit-carrying columns, written as CSV or JSON.
//!
//! Column names carry their unit as a suffix (`x_m`, `theta_deg`, `frequency_hz`) so a CSV
//! header is self-describing for pandas, polars and DuckDB; the unit is also stored apart (for
//! plot axis labels and the JSON form). Floats are written in Rust's shortest round-trip form,
//! so a CSV read back gives the same bits; NaN is written as an empty cell (read as null/NaN).

use crate::output::atomic::write_atomic;
use anyhow::ensure;
use serde_json::{Map, Value, json};
use std::path::Path;

/// The values of one column.
#[derive(Debug, Clone, PartialEq)]
pub enum ColumnData {
    /// Floating-point values in the column's unit.
    F64(Vec<f64>),
    /// Text values (labels, statuses).
    Text(Vec<String>),
}

impl ColumnData {
    fn len(&self) -> usize {
        match self {
            Self::F64(v) => v.len(),
            Self::Text(v) => v.len(),
        }
    }
}

/// One named column.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// Machine name including the unit suffix, e.g. `deflection_down_m`.
    pub name: String,
    /// Unit in human form, e.g. `m`, `m/s²`, `deg`; empty for text or dimensionless columns.
    pub unit: String,
    /// The values.
    pub data: ColumnData,
}

/// A rectangular table of named columns, all of the same length.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table {
    columns: Vec<Column>,
}

impl Table {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a float column (builder style). Panics if its length differs from earlier
    /// columns: that is a programming error, not a user input error.
    #[must_use]
    pub fn with_f64(mut self, name: &str, unit: &str, values: Vec<f64>) -> Self {
        self.push(name, unit, ColumnData::F64(values));
        self
    }

    /// Adds a text column (builder style); same length rule as [`Table::with_f64`].
    #[must_use]
    pub fn with_str(mut self, name: &str, values: Vec<String>) -> Self {
        self.push(name, "", ColumnData::Text(values));
        self
    }

    fn push(&mut self, name: &str, unit: &str, data: ColumnData) {
        if let Some(first) = self.columns.first() {
            assert_eq!(
                first.data.len(),
                data.len(),
                "column {name} has {} rows, the table has {}",
                data.len(),
                first.data.len()
            );
        }
        self.columns.push(Column {
            name: name.to_owned(),
            unit: unit.to_owned(),
            data,
        });
    }

    /// The columns in order.
    pub fn columns(&self) -> &[Column] {
        &self.columns
    }

    /// The column called `name`, if any.
    pub fn column(&self, name: &str) -> Option<&Column> {
        self.columns.iter().find(|c| c.name == name)
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, |c| c.data.len())
    }

    /// Whether the table has no rows.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The header row (column names).
    pub fn header(&self) -> Vec<&str> {
        self.columns.iter().map(|c| c.name.as_str()).collect()
    }

    /// Row `i` as CSV cells.
    pub fn row_cells(&self, i: usize) -> Vec<String> {
        self.columns
            .iter()
            .map(|c| match &c.data {
                ColumnData::F64(v) => format_float(v[i]),
                ColumnData::Text(v) => v[i].clone(),
            })
            .collect()
    }

    /// Writes the table as CSV to `out`.
    pub fn write_csv_to(&self, out: &mut dyn std::io::Write) -> anyhow::Result<()> {
        ensure!(
            !self.columns.is_empty(),
            "a table needs at least one column"
        );
        self.check_no_infinity()?;
        let mut w = csv::Writer::from_writer(out);
        w.write_record(self.header())?;
        for i in 0..self.len() {
            w.write_record(self.row_cells(i))?;
        }
        w.flush()?;
        Ok(())
    }

    /// Refuses a table with an infinite cell: an empty cell (NaN) means "no value", which
    /// a column may have; `inf` is a number no model should produce (issue 13, item 7).
    pub fn check_no_infinity(&self) -> anyhow::Result<()> {
        for c in &self.columns {
            if let ColumnData::F64(v) = &c.data
                && let Some(row) = v.iter().position(|x| x.is_infinite())
            {
                anyhow::bail!(
                    "table column {} has {} in row {}: the inputs are outside the model's range; \
                     the table was not written",
                    c.name,
                    v[row],
                    row + 1
                );
            }
        }
        Ok(())
    }

    /// Writes the table as a CSV file, atomically (see [`crate::output::atomic`]).
    pub fn write_csv(&self, path: &Path) -> anyhow::Result<()> {
        write_atomic(path, |w| self.write_csv_to(w))
            .map_err(|e| crate::output::atomic::naming_path(e, "writing table", path))
    }

    /// The table as JSON: `{"units": {name: unit}, "rows": [{name: value, ...}, ...]}`
    /// (NaN becomes `null`). `pandas.json_normalize(doc["rows"])` reads the rows.
    pub fn to_json(&self) -> Value {
        let units: Map<String, Value> = self
            .columns
            .iter()
            .map(|c| (c.name.clone(), Value::String(c.unit.clone())))
            .collect();
        let rows: Vec<Value> = (0..self.len())
            .map(|i| {
                let row: Map<String, Value> = self
                    .columns
                    .iter()
                    .map(|c| {
                        let v = match &c.data {
                            ColumnData::F64(v) => json_number(v[i]),
                            ColumnData::Text(v) => Value::String(v[i].clone()),
                        };
                        (c.name.clone(), v)
                    })
                    .collect();
                Value::Object(row)
            })
            .collect();
        json!({ "units": units, "rows": rows })
    }
}

/// Shortest round-trip decimal form of `x`; NaN as an empty cell, infinities as `inf`/`-inf`
/// (tables refuse infinite cells before writing, [`Table::check_no_infinity`]).
pub fn format_float(x: f64) -> String {
    if x.is_nan() {
        String::new()
    } else if x.is_infinite() {
        if x > 0.0 { "inf".into() } else { "-inf".into() }
    } else {
        format!("{x:?}")
    }
}

/// `x` as a JSON number, or `null` when it is not finite (JSON has no NaN).
pub fn json_number(x: f64) -> Value {
    serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_round_trips_floats_exactly() {
        let values = vec![0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, f64::NAN];
        let t = Table::new().with_f64("x_m", "m", values.clone()).with_str(
            "label",
            vec!["a".into(), "b,c".into(), "d".into(), "e".into(), "f".into()],
        );
        let mut buf = Vec::new();
        t.write_csv_to(&mut buf).unwrap();
        let text = String::from_utf8(buf).unwrap();
        let mut r = csv::Reader::from_reader(text.as_bytes());
        assert_eq!(r.headers().unwrap(), vec!["x_m", "label"]);
        let read: Vec<String> = r.records().map(|rec| rec.unwrap()[0].to_owned()).collect();
        for (orig, cell) in values.iter().zip(&read) {
            if orig.is_nan() {
                assert_eq!(cell, "");
            } else {
                assert_eq!(cell.parse::<f64>().unwrap().to_bits(), orig.to_bits());
            }
        }
    }

    /// Issue 13, item 7: no table is written with an infinite cell (NaN, an empty cell, is
    /// "no value" and stays allowed), and the file is not created.
    #[test]
    fn a_table_with_an_infinite_cell_is_not_written() {
        let t = Table::new().with_f64("tension_n", "N", vec![1.0, f64::INFINITY]);
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.csv");
        let e = t.write_csv(&path).unwrap_err();
        assert!(
            format!("{e:#}").contains("tension_n has inf in row 2"),
            "{e:#}"
        );
        assert!(!path.exists());
        let nan = Table::new().with_f64("y_m", "m", vec![f64::NAN, 1.0]);
        nan.write_csv(&path).unwrap();
    }

    #[test]
    fn json_has_units_and_rows() {
        let t = Table::new().with_f64("y_m", "m", vec![1.5, f64::NAN]);
        let j = t.to_json();
        assert_eq!(j["units"]["y_m"], "m");
        assert_eq!(j["rows"][0]["y_m"], 1.5);
        assert!(j["rows"][1]["y_m"].is_null());
    }
}
