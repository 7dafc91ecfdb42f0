//! The HDF5 layer: one file opened from its bytes in memory, and what the pose readers need
//! from it — numeric arrays as `f64`, compound tables by field name, strings, attributes —
//! with every failure turned into the crate's [`Error`] naming the file and the dataset.
//!
//! This is the only place that names the `hdf5-reader` crate (pure Rust, no C library), so
//! that the decoder can be swapped. Work-arounds for what it does not do:
//! - it reads a dataset only as its stored type (`read_array::<f64>` refuses `float32`), so
//!   numbers are decoded here from the raw bytes of any integer, float, bitfield or enum type
//!   in either byte order ([`number`], in `numbers`);
//! - compound tables are read as raw rows and their fields decoded by offset ([`Table`]).
//!
//! Array layout: [`Array::data`] is row-major (C order) over [`Array::shape`], as stored.
//! Bounds: a read is refused before allocation when it would decode more than
//! [`read_limit`] bytes, or when its values as `f64` would take more than that (a byte type
//! takes 8 times its stored size), and the chunk cache is kept small. The limit is at least
//! 256 MiB even for a small file, since chunks never written are the fill value and take no
//! space in the file; a dataset whose extent exceeds its own declared maximum is damaged (the
//! HDF5 library refuses to open it) and is refused before it is read, so that a few changed
//! bytes cannot turn a small file into the largest read (the page's wasm memory is at most 4 GB).

use crate::error::{Error, Result};
use hdf5_reader::group::Group;
use hdf5_reader::{Dataset, Datatype, Hdf5File, OpenOptions};

mod numbers;
use numbers::scalar_width;
pub use numbers::{number, type_name};

/// The HDF5 signature, the first 8 bytes of every file without a user block.
pub const SIGNATURE: &[u8] = b"\x89HDF\r\n\x1a\n";

/// Largest decoded read, in bytes, for a file of `len` bytes: 64 times the file (deflate's
/// ratio on runs of equal values) but at least 256 MiB and at most 2 GiB.
pub fn read_limit(len: usize) -> usize {
    len.saturating_mul(64).clamp(256 << 20, 2 << 30)
}

/// Chunk cache: the readers read each dataset once, front to back, so a cache only needs to
/// hold the chunks of one read.
const CHUNK_CACHE: usize = 8 << 20;

/// An open HDF5 file and its name (for messages).
pub struct H5 {
    /// The file's name.
    pub file: String,
    inner: Hdf5File,
    /// [`read_limit`] of the file.
    limit: usize,
}

/// A numeric dataset as `f64`, row-major over `shape`.
#[derive(Debug, Clone, PartialEq)]
pub struct Array {
    /// Extent of each dimension.
    pub shape: Vec<usize>,
    /// The values, row-major.
    pub data: Vec<f64>,
}

/// A compound (table) dataset: `rows` records of `size` bytes, decoded field by field.
pub struct Table {
    path: String,
    /// Number of records.
    pub rows: usize,
    size: usize,
    fields: Vec<(String, usize, Datatype)>,
    bytes: Vec<u8>,
}

fn fail(file: &str, path: &str, why: impl std::fmt::Display) -> Error {
    Error::Parse {
        file: file.to_string(),
        line: None,
        message: format!("dataset `{path}`: {why}"),
    }
}

impl H5 {
    /// Opens `bytes` (taken, not copied) as an HDF5 file; a damaged or truncated file is
    /// refused with the decoder's reason.
    pub fn open(file: &str, bytes: Vec<u8>) -> Result<H5> {
        let limit = read_limit(bytes.len());
        let opts = OpenOptions::default()
            .with_max_read_bytes(limit)
            .with_chunk_cache_bytes(CHUNK_CACHE);
        let inner = Hdf5File::from_vec_with_options(bytes, opts).map_err(|e| Error::Parse {
            file: file.to_string(),
            line: None,
            message: format!("not a readable HDF5 file ({e}); is it truncated?"),
        })?;
        Ok(H5 {
            file: file.to_string(),
            inner,
            limit,
        })
    }

    /// The error for dataset or group `path`.
    pub fn fail(&self, path: &str, why: impl std::fmt::Display) -> Error {
        fail(&self.file, path, why)
    }

    /// The group at `path`, if there is one.
    pub fn group(&self, path: &str) -> Option<Group> {
        self.inner.group(path).ok()
    }

    /// The dataset at `path`, if there is one.
    pub fn dataset(&self, path: &str) -> Option<Dataset> {
        self.inner.dataset(path).ok()
    }

    /// True if `path` names a dataset.
    pub fn has(&self, path: &str) -> bool {
        self.dataset(path).is_some()
    }

    fn need(&self, path: &str) -> Result<Dataset> {
        let ds = self
            .inner
            .dataset(path)
            .map_err(|e| self.fail(path, format!("cannot be opened ({e})")))?;
        if let Some(max) = ds.max_dims() {
            let shape = ds.shape();
            if max.len() == shape.len() && shape.iter().zip(max).any(|(d, m)| d > m) {
                return Err(self.fail(
                    path,
                    format!(
                        "has extent {shape:?} beyond its declared maximum {max:?} (a damaged file)"
                    ),
                ));
            }
        }
        Ok(ds)
    }

    /// The names of the root group's members (groups, then datasets), for messages.
    pub fn top_level(&self) -> Vec<String> {
        match self.inner.root_group().and_then(|g| g.member_names()) {
            Ok((groups, datasets)) => groups
                .into_iter()
                .map(|g| format!("{g}/"))
                .chain(datasets)
                .collect(),
            Err(_) => Vec::new(),
        }
    }

    /// The shape of dataset `path`.
    pub fn shape(&self, path: &str) -> Result<Vec<usize>> {
        Ok(self
            .need(path)?
            .shape()
            .iter()
            .map(|&d| d as usize)
            .collect())
    }

    /// Numeric dataset `path` as `f64` (integers, floats, bitfields, enums).
    pub fn array(&self, path: &str) -> Result<Array> {
        let ds = self.need(path)?;
        array_of(&self.file, path, &ds, self.limit)
    }

    /// Compound dataset `path`.
    pub fn table(&self, path: &str) -> Result<Table> {
        let ds = self.need(path)?;
        let Datatype::Compound { size, fields } = ds.dtype().clone() else {
            return Err(self.fail(path, "is not a table (compound type)"));
        };
        let bytes = ds
            .read_raw_bytes()
            .map_err(|e| self.fail(path, format!("cannot be read ({e})")))?;
        let size = size as usize;
        let rows = bytes.len().checked_div(size).unwrap_or(0);
        let fields = fields
            .into_iter()
            .map(|f| (f.name, f.byte_offset as usize, f.datatype))
            .collect();
        Ok(Table {
            path: path.to_string(),
            rows,
            size,
            fields,
            bytes,
        })
    }

    /// String dataset `path` (fixed or variable length), one string per element.
    pub fn strings(&self, path: &str) -> Result<Vec<String>> {
        self.need(path)?
            .read_strings()
            .map_err(|e| self.fail(path, format!("is not readable as text ({e})")))
    }

    /// Attribute `name` of the object (group or dataset) at `path`, as a number.
    pub fn attr_f64(&self, path: &str, name: &str) -> Option<f64> {
        self.attribute(path, name)
            .and_then(|a| a.read_as_f64().ok())
    }

    /// Attribute `name` of the object at `path`, as text (a string, or the first of several).
    pub fn attr_string(&self, path: &str, name: &str) -> Option<String> {
        let a = self.attribute(path, name)?;
        a.read_string()
            .ok()
            .or_else(|| a.read_strings().ok().and_then(|s| s.into_iter().next()))
    }

    /// Attribute `name` of the object at `path`, as a list of strings.
    pub fn attr_strings(&self, path: &str, name: &str) -> Option<Vec<String>> {
        self.attribute(path, name)?.read_strings().ok()
    }

    fn attribute(&self, path: &str, name: &str) -> Option<hdf5_reader::Attribute> {
        let attrs = match self.inner.dataset(path) {
            Ok(d) if path != "/" => d.attributes(),
            _ => self.inner.group(path).ok()?.attributes().ok()?,
        };
        attrs.into_iter().find(|a| a.name == name)
    }

    /// The child groups of the group at `path` (names), in the file's order.
    pub fn child_groups(&self, path: &str) -> Vec<String> {
        self.group(path)
            .and_then(|g| g.member_names().ok())
            .map(|(g, _)| g)
            .unwrap_or_default()
    }
}

fn array_of(file: &str, path: &str, ds: &Dataset, limit: usize) -> Result<Array> {
    let dt = ds.dtype().clone();
    let width = scalar_width(&dt)
        .ok_or_else(|| fail(file, path, format!("is not numeric ({})", type_name(&dt))))?;
    let values = ds
        .shape()
        .iter()
        .try_fold(1u64, |n, &d| n.checked_mul(d))
        .unwrap_or(u64::MAX);
    let as_f64 = values.saturating_mul(std::mem::size_of::<f64>() as u64);
    if as_f64 > limit as u64 {
        return Err(fail(
            file,
            path,
            format!(
                "holds {values} values, {} MiB as numbers, beyond the read limit of {} MiB for this file",
                as_f64 >> 20,
                limit >> 20
            ),
        ));
    }
    let bytes = ds
        .read_raw_bytes()
        .map_err(|e| fail(file, path, format!("cannot be read ({e})")))?;
    let data: Vec<f64> = bytes
        .chunks_exact(width)
        .map(|b| number(&dt, b).unwrap_or(f64::NAN))
        .collect();
    let shape: Vec<usize> = ds.shape().iter().map(|&d| d as usize).collect();
    if shape.iter().product::<usize>() != data.len() {
        return Err(fail(
            file,
            path,
            format!(
                "holds {} values, its shape {shape:?} says otherwise",
                data.len()
            ),
        ));
    }
    Ok(Array { shape, data })
}

impl Table {
    fn field(&self, name: &str) -> Result<(usize, &Datatype)> {
        self.fields
            .iter()
            .find(|f| f.0 == name)
            .map(|f| (f.1, &f.2))
            .ok_or_else(|| Error::Data {
                file: String::new(),
                message: format!("table `{}` has no field `{name}`", self.path),
            })
    }

    /// True if the table has field `name`.
    pub fn has(&self, name: &str) -> bool {
        self.fields.iter().any(|f| f.0 == name)
    }

    /// The bytes of record `row` (empty past the end).
    fn record(&self, row: usize) -> &[u8] {
        self.bytes
            .get(row * self.size..(row + 1) * self.size)
            .unwrap_or(&[])
    }

    /// Numeric field `name` of every record (`NaN` where a value cannot be decoded).
    pub fn column(&self, h5: &H5, name: &str) -> Result<Vec<f64>> {
        let (off, dt) = self
            .field(name)
            .map_err(|_| h5.fail(&self.path, format!("has no field `{name}`")))?;
        let w = scalar_width(dt)
            .ok_or_else(|| h5.fail(&self.path, format!("field `{name}` is not numeric")))?;
        Ok((0..self.rows)
            .map(|r| {
                self.record(r)
                    .get(off..off + w)
                    .and_then(|b| number(dt, b))
                    .unwrap_or(f64::NAN)
            })
            .collect())
    }

    /// Field `name` holding an array of numbers (pandas' `values_block_k`): per record its
    /// values, flattened, and the count per record.
    pub fn block(&self, h5: &H5, name: &str) -> Result<(Vec<f64>, usize)> {
        let (off, dt) = self
            .field(name)
            .map_err(|_| h5.fail(&self.path, format!("has no field `{name}`")))?;
        let (base, count) = match dt {
            Datatype::Array { base, dims } => {
                (base.as_ref(), dims.iter().product::<u64>() as usize)
            }
            other => (other, 1),
        };
        let w = scalar_width(base)
            .ok_or_else(|| h5.fail(&self.path, format!("field `{name}` is not numeric")))?;
        let mut out = Vec::with_capacity(self.rows.saturating_mul(count));
        for r in 0..self.rows {
            let rec = self.record(r);
            for k in 0..count {
                let at = off + k * w;
                out.push(
                    rec.get(at..at + w)
                        .and_then(|b| number(base, b))
                        .unwrap_or(f64::NAN),
                );
            }
        }
        Ok((out, count))
    }

    /// Field `name` as text where it is a fixed-length string (`None` per record otherwise).
    pub fn text(&self, name: &str) -> Vec<Option<String>> {
        let Ok((
            off,
            Datatype::String {
                size: hdf5_reader::StringSize::Fixed(n),
                ..
            },
        )) = self.field(name)
        else {
            return vec![None; self.rows];
        };
        let n = *n as usize;
        (0..self.rows)
            .map(|r| {
                let b = self.record(r).get(off..off + n)?;
                let end = b.iter().position(|&c| c == 0).unwrap_or(b.len());
                Some(String::from_utf8_lossy(&b[..end]).trim_end().to_string())
            })
            .collect()
    }

    /// The names of the fields, in the record's order.
    pub fn field_names(&self) -> Vec<&str> {
        self.fields.iter().map(|f| f.0.as_str()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn garbage_is_refused_not_panicked_on() {
        let mut bytes = SIGNATURE.to_vec();
        bytes.extend_from_slice(&[0xFF; 100]);
        assert!(H5::open("x.h5", bytes).is_err());
        assert!(H5::open("x.h5", SIGNATURE[..4].to_vec()).is_err());
    }
}
