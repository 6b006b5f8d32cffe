//! Parquet output (cargo feature `parquet`): a table of text cells written with typed columns.
//!
//! Column types are inferred from the cells: `point` as UInt64, a column whose non-empty cells
//! all parse as numbers as Float64 (empty cells become nulls), anything else as Utf8. pandas
//! (`read_parquet`), polars and DuckDB read the file directly. [`read_parquet`] turns such a
//! file back into the same text cells (for `sweep merge`).

use crate::output::atomic::finish_atomic;
use crate::output::table::format_float;
use anyhow::{Context, bail};
use arrow_array::{Array, ArrayRef, Float64Array, RecordBatch, StringArray, UInt64Array};
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::ArrowWriter;
use parquet::file::properties::WriterProperties;
use std::path::Path;
use std::sync::Arc;

/// Column types inferred from text cells (see the module docs), one row at a time, so that a
/// table can be typed in one pass and written in another without holding it in memory.
#[derive(Debug, Clone)]
pub struct ColumnTypes {
    names: Vec<String>,
    /// Per column: every cell so far parses as u64 (only tracked for `point`).
    all_unsigned: Vec<bool>,
    /// Per column: every cell so far is empty or parses as f64.
    all_numbers: Vec<bool>,
    /// Per column: some cell so far is not empty.
    any_value: Vec<bool>,
}

impl ColumnTypes {
    /// No rows seen yet.
    pub fn new(header: &[String]) -> Self {
        let n = header.len();
        Self {
            names: header.to_vec(),
            all_unsigned: header.iter().map(|h| h == "point").collect(),
            all_numbers: vec![true; n],
            any_value: vec![false; n],
        }
    }

    /// Takes one row's cells into account (missing cells count as empty).
    pub fn observe(&mut self, row: &[String]) {
        for i in 0..self.names.len() {
            let cell = row.get(i).map_or("", String::as_str);
            if self.all_unsigned[i] && cell.parse::<u64>().is_err() {
                self.all_unsigned[i] = false;
            }
            if !cell.is_empty() {
                self.any_value[i] = true;
                if self.all_numbers[i] && cell.parse::<f64>().is_err() {
                    self.all_numbers[i] = false;
                }
            }
        }
    }

    fn data_type(&self, i: usize) -> DataType {
        if self.all_unsigned[i] {
            DataType::UInt64
        } else if self.all_numbers[i] && self.any_value[i] {
            DataType::Float64
        } else {
            DataType::Utf8
        }
    }

    fn schema(&self) -> Arc<Schema> {
        Arc::new(Schema::new(
            (0..self.names.len())
                .map(|i| {
                    let t = self.data_type(i);
                    let nullable = t == DataType::Float64;
                    Field::new(&self.names[i], t, nullable)
                })
                .collect::<Vec<_>>(),
        ))
    }

    /// One column of `rows` as an Arrow array of its inferred type.
    fn array(&self, i: usize, rows: &[Vec<String>]) -> ArrayRef {
        let cells = rows.iter().map(|r| r.get(i).map_or("", String::as_str));
        match self.data_type(i) {
            DataType::UInt64 => Arc::new(UInt64Array::from_iter_values(
                cells.map(|c| c.parse::<u64>().unwrap_or_default()),
            )),
            DataType::Float64 => Arc::new(
                cells
                    .map(|c| c.parse::<f64>().ok())
                    .collect::<Float64Array>(),
            ),
            _ => Arc::new(StringArray::from_iter_values(cells)),
        }
    }
}

/// Rows handed to a streaming Parquet write, written in batches.
pub struct ParquetSink<'a> {
    writer: ArrowWriter<std::fs::File>,
    types: &'a ColumnTypes,
    schema: Arc<Schema>,
    batch: Vec<Vec<String>>,
}

/// Rows per record batch of a streaming write.
const BATCH_ROWS: usize = 65_536;

impl ParquetSink<'_> {
    /// Appends one row (text cells in header order, of the types the rows were typed with).
    pub fn push(&mut self, row: Vec<String>) -> anyhow::Result<()> {
        self.batch.push(row);
        if self.batch.len() >= BATCH_ROWS {
            self.flush_batch()?;
        }
        Ok(())
    }

    fn flush_batch(&mut self) -> anyhow::Result<()> {
        if self.batch.is_empty() {
            return Ok(());
        }
        let arrays: Vec<ArrayRef> = (0..self.types.names.len())
            .map(|i| self.types.array(i, &self.batch))
            .collect();
        let batch = RecordBatch::try_new(self.schema.clone(), arrays)
            .context("building the Parquet table")?;
        self.writer.write(&batch)?;
        self.batch.clear();
        Ok(())
    }
}

/// Writes a Parquet table of the given column types atomically: `fill` pushes the rows,
/// which go to disk in batches of 65 536 (memory does not grow with the table).
pub fn write_parquet_streaming(
    path: &Path,
    types: &ColumnTypes,
    fill: impl FnOnce(&mut ParquetSink<'_>) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    finish_atomic(path, |tmp| {
        let file = std::fs::File::create(tmp)
            .with_context(|| format!("cannot create {}", tmp.display()))?;
        let schema = types.schema();
        let mut sink = ParquetSink {
            // One row group per batch, so the encoder holds at most one batch either.
            writer: ArrowWriter::try_new(
                file,
                schema.clone(),
                Some(
                    WriterProperties::builder()
                        .set_max_row_group_row_count(Some(BATCH_ROWS))
                        .build(),
                ),
            )?,
            types,
            schema,
            batch: Vec::new(),
        };
        fill(&mut sink)?;
        sink.flush_batch()?;
        let file = sink.writer.into_inner()?;
        file.sync_all()
            .with_context(|| format!("cannot write {}", tmp.display()))?;
        Ok(())
    })
    .map_err(|e| crate::output::atomic::naming_path(e, "writing", path))
}

/// The text of row `i` of `column` as [`write_parquet_streaming`]'s input had it: integers and strings
/// verbatim, floats in the CSV's shortest round-trip form, nulls as empty cells.
fn cell_text(column: &ArrayRef, i: usize, name: &str, path: &Path) -> anyhow::Result<String> {
    if column.is_null(i) {
        return Ok(String::new());
    }
    let any = column.as_any();
    if let Some(a) = any.downcast_ref::<UInt64Array>() {
        Ok(a.value(i).to_string())
    } else if let Some(a) = any.downcast_ref::<Float64Array>() {
        Ok(format_float(a.value(i)))
    } else if let Some(a) = any.downcast_ref::<StringArray>() {
        Ok(a.value(i).to_owned())
    } else {
        bail!(
            "{}: column {name} has type {}, not one a sweep table uses (UInt64, Float64, Utf8)",
            path.display(),
            column.data_type()
        )
    }
}

/// A Parquet table written by [`write_parquet_streaming`]: its header and a reader of its rows as
/// text cells, one record batch in memory at a time.
#[allow(clippy::type_complexity)]
pub fn parquet_rows(
    path: &Path,
) -> anyhow::Result<(
    Vec<String>,
    Box<dyn Iterator<Item = anyhow::Result<Vec<String>>>>,
)> {
    use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
    let file =
        std::fs::File::open(path).with_context(|| format!("cannot read {}", path.display()))?;
    let builder = ParquetRecordBatchReaderBuilder::try_new(file)
        .with_context(|| format!("{} is not a Parquet file", path.display()))?;
    let header: Vec<String> = builder
        .schema()
        .fields()
        .iter()
        .map(|f| f.name().clone())
        .collect();
    let names = header.clone();
    let path = path.to_owned();
    let rows = builder.build()?.flat_map(move |batch| {
        let rows: Vec<anyhow::Result<Vec<String>>> = match batch {
            Err(e) => vec![Err(
                anyhow::Error::new(e).context(format!("cannot read {}", path.display()))
            )],
            Ok(batch) => (0..batch.num_rows())
                .map(|i| {
                    batch
                        .columns()
                        .iter()
                        .zip(&names)
                        .map(|(column, name)| cell_text(column, i, name, &path))
                        .collect()
                })
                .collect(),
        };
        rows
    });
    Ok((header, Box::new(rows)))
}

/// Reads a Parquet table written by [`write_parquet_streaming`] back as (header, rows of text cells).
pub fn read_parquet(path: &Path) -> anyhow::Result<(Vec<String>, Vec<Vec<String>>)> {
    let (header, rows) = parquet_rows(path)?;
    Ok((header, rows.collect::<anyhow::Result<_>>()?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_values_are_stored_as_the_decimals_of_their_definition() {
        // Issue 14, item 6: a sweep's axis values reach the Float64 column as the doubles of
        // their decimal literals (reference: Rust's parse of "0.30", "0.31", …, "0.60").
        let axis = cableride::sweep::Axis::parse("command.max_velocity=0.3:0.6:0.01").unwrap();
        let values = axis.numbers().unwrap();
        let header = vec!["point".to_string(), "command.max_velocity".to_string()];
        let rows: Vec<Vec<String>> = values
            .iter()
            .enumerate()
            .map(|(i, v)| vec![i.to_string(), format_float(*v)])
            .collect();
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("axis.parquet");
        let mut types = ColumnTypes::new(&header);
        for row in &rows {
            types.observe(row);
        }
        write_parquet_streaming(&path, &types, |sink| {
            for row in &rows {
                sink.push(row.clone())?;
            }
            Ok(())
        })
        .unwrap();
        use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
        let file = std::fs::File::open(&path).unwrap();
        let mut stored = Vec::new();
        for batch in ParquetRecordBatchReaderBuilder::try_new(file)
            .unwrap()
            .build()
            .unwrap()
        {
            let batch = batch.unwrap();
            let column = batch
                .column(1)
                .as_any()
                .downcast_ref::<Float64Array>()
                .unwrap();
            stored.extend((0..column.len()).map(|i| column.value(i)));
        }
        let literals: Vec<f64> = (30..=60)
            .map(|c| format!("0.{c:02}").parse().unwrap())
            .collect();
        assert_eq!(stored, literals);
        assert!(stored.contains(&0.33));
    }

    #[test]
    fn tables_longer_than_a_batch_round_trip_cell_for_cell() {
        // 70 000 rows: two record batches. Numbers written as the CSV writes them, some empty
        // (→ null), a text column and the point index.
        let header: Vec<String> = ["point", "x", "y", "status"]
            .iter()
            .map(std::string::ToString::to_string)
            .collect();
        let rows: Vec<Vec<String>> = (0..70_000u64)
            .map(|p| {
                let x = p as f64 * 0.1;
                vec![
                    p.to_string(),
                    format_float(x),
                    if p % 7 == 0 {
                        String::new()
                    } else {
                        format_float((x * 1.3).sin())
                    },
                    if p % 7 == 0 { "error" } else { "ok" }.to_string(),
                ]
            })
            .collect();
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.parquet");
        let mut types = ColumnTypes::new(&header);
        for row in &rows {
            types.observe(row);
        }
        write_parquet_streaming(&path, &types, |sink| {
            for row in &rows {
                sink.push(row.clone())?;
            }
            Ok(())
        })
        .unwrap();
        let (h, back) = read_parquet(&path).unwrap();
        assert_eq!(h, header);
        assert_eq!(back, rows);
        // Only the table: no temporary file left behind.
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }
}
