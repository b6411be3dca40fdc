//! Parquet files of a flight's recording (`hpr sim --export FILE.parquet`) and of a run's
//! columns (`hpr mc --export FILE.parquet`): one row group, a column for each of the CSV's,
//! under the same names (units in them), numbers as doubles (NaN where the CSV is empty) and
//! texts as UTF-8 strings, uncompressed. Written with the `parquet` crate's own column writers:
//! a table of plain columns needs none of Arrow's arrays.

use std::path::Path;
use std::sync::Arc;

use hpr_api::{HprError, Result};
use parquet::basic::{LogicalType, Repetition, Type as PhysicalType};
use parquet::data_type::{ByteArray, ByteArrayType, DoubleType};
use parquet::file::properties::WriterProperties;
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::Type;

/// One column's values.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    /// Numbers, one a row.
    Numbers(Vec<f64>),
    /// Texts, one a row.
    Texts(Vec<String>),
}

fn parquet_error(path: &Path) -> impl Fn(parquet::errors::ParquetError) -> HprError + '_ {
    move |error| HprError::Model(format!("{} could not be written as Parquet: {error}", path.display()))
}

/// Writes `columns`, each named, all of one length, to `path`.
pub fn write_parquet(path: &Path, columns: &[(String, Values)]) -> Result<()> {
    let error = parquet_error(path);
    let fields = columns
        .iter()
        .map(|(name, values)| {
            let field = match values {
                Values::Numbers(_) => Type::primitive_type_builder(name, PhysicalType::DOUBLE),
                Values::Texts(_) => Type::primitive_type_builder(name, PhysicalType::BYTE_ARRAY)
                    .with_logical_type(Some(LogicalType::String)),
            };
            Ok(Arc::new(field.with_repetition(Repetition::REQUIRED).build().map_err(&error)?))
        })
        .collect::<Result<Vec<_>>>()?;
    let schema = Arc::new(Type::group_type_builder("hpr").with_fields(fields).build().map_err(&error)?);
    let file = std::fs::File::create(path).map_err(|e| HprError::io(path, &e))?;
    let mut writer =
        SerializedFileWriter::new(file, schema, Arc::new(WriterProperties::builder().build())).map_err(&error)?;
    let mut row_group = writer.next_row_group().map_err(&error)?;
    for (name, values) in columns {
        let mut column = row_group
            .next_column()
            .map_err(&error)?
            .ok_or_else(|| HprError::Model(format!("the Parquet schema has no column for `{name}`")))?;
        match values {
            Values::Numbers(numbers) => {
                column.typed::<DoubleType>().write_batch(numbers, None, None).map_err(&error)?;
            }
            Values::Texts(texts) => {
                let bytes: Vec<ByteArray> = texts.iter().map(|text| ByteArray::from(text.as_str())).collect();
                column.typed::<ByteArrayType>().write_batch(&bytes, None, None).map_err(&error)?;
            }
        }
        column.close().map_err(&error)?;
    }
    row_group.close().map_err(&error)?;
    writer.close().map_err(&error)?;
    Ok(())
}
