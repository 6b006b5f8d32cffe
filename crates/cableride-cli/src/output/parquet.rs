//! Parquet output (cargo feature `parquet`): a table of text cells written with typed columns.
//!
//! Column types are inferred from the cells: `point` as UInt64, a column whose non-empty cells
//! all parse as numbers as Float64 (empty cells become nulls), anything else as Utf8. pandas
//! (`read_parquet`), polars and DuckDB read the file directly. [`read_parquet`] turns such a
//! file back into the same text cells (for `sweep merge`).

use crate::output::atomic::write_atomic;
use crate::output::table::format_float;
use anyhow::{Context, bail};
use arrow_array::{Array, ArrayRef, Float64Array, RecordBatch, StringArray, UInt64Array};
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::ArrowWriter;
use std::path::Path;
use std::sync::Arc;

fn column(name: &str, cells: Vec<&str>) -> (Field, ArrayRef) {
    if name == "point" {
        if let Ok(v) = cells
            .iter()
            .map(|c| c.parse::<u64>())
            .collect::<Result<Vec<_>, _>>()
        {
            return (
                Field::new(name, DataType::UInt64, false),
                Arc::new(UInt64Array::from(v)),
            );
        }
    }
    let numbers: Option<Vec<Option<f64>>> = cells
        .iter()
        .map(|c| {
            if c.is_empty() {
                Some(None)
            } else {
                c.parse::<f64>().ok().map(Some)
            }
        })
        .collect();
    match numbers {
        Some(v) if cells.iter().any(|c| !c.is_empty()) => (
            Field::new(name, DataType::Float64, true),
            Arc::new(Float64Array::from(v)),
        ),
        _ => (
            Field::new(name, DataType::Utf8, false),
            Arc::new(StringArray::from(cells)),
        ),
    }
}

/// Writes `rows` (text cells, one per header column) as a Parquet file, atomically.
pub fn write_parquet(path: &Path, header: &[String], rows: &[&Vec<String>]) -> anyhow::Result<()> {
    let (fields, arrays): (Vec<Field>, Vec<ArrayRef>) = header
        .iter()
        .enumerate()
        .map(|(i, name)| {
            column(
                name,
                rows.iter()
                    .map(|r| r.get(i).map_or("", String::as_str))
                    .collect(),
            )
        })
        .unzip();
    let schema = Arc::new(Schema::new(fields));
    let batch =
        RecordBatch::try_new(schema.clone(), arrays).context("building the Parquet table")?;
    let mut bytes = Vec::new();
    {
        let mut writer = ArrowWriter::try_new(&mut bytes, schema, None)?;
        writer.write(&batch)?;
        writer.close()?;
    }
    write_atomic(path, |w| Ok(w.write_all(&bytes)?))
}

/// The text of row `i` of `column` as [`write_parquet`]'s input had it: integers and strings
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

/// Reads a Parquet table written by [`write_parquet`] back as (header, rows of text cells).
pub fn read_parquet(path: &Path) -> anyhow::Result<(Vec<String>, Vec<Vec<String>>)> {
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
    let mut rows = Vec::new();
    for batch in builder.build()? {
        let batch = batch.with_context(|| format!("cannot read {}", path.display()))?;
        for i in 0..batch.num_rows() {
            let row = batch
                .columns()
                .iter()
                .zip(&header)
                .map(|(column, name)| cell_text(column, i, name, path))
                .collect::<anyhow::Result<Vec<String>>>()?;
            rows.push(row);
        }
    }
    Ok((header, rows))
}
