//! Numbers from the raw bytes of an HDF5 dataset, whatever its stored type: integers of 1, 2,
//! 4 or 8 bytes (signed by two's complement), `float32` and `float64` (IEEE 754), bitfields
//! and enums (their base type), in little- or big-endian byte order, each as `f64`. The
//! decoder reads a dataset only as its stored type, so the pose readers get every numeric
//! value through [`number`]. Layout: one value per `width` bytes, as stored.

use hdf5_reader::Datatype;

/// Bytes of one value of a numeric type, `None` for other types.
pub(super) fn scalar_width(dt: &Datatype) -> Option<usize> {
    match dt {
        Datatype::FixedPoint { size, .. } | Datatype::Bitfield { size, .. }
            if matches!(size, 1 | 2 | 4 | 8) =>
        {
            Some(*size as usize)
        }
        Datatype::FloatingPoint { size, .. } if matches!(size, 4 | 8) => Some(*size as usize),
        Datatype::Enum { base, .. } => scalar_width(base),
        _ => None,
    }
}

/// A short name of a datatype for messages.
pub fn type_name(dt: &Datatype) -> &'static str {
    match dt {
        Datatype::FixedPoint { .. } => "integer",
        Datatype::FloatingPoint { .. } => "float",
        Datatype::String { .. } => "string",
        Datatype::Compound { .. } => "compound",
        Datatype::Array { .. } => "array",
        Datatype::Enum { .. } => "enum",
        Datatype::VarLen { .. } => "variable-length",
        Datatype::Opaque { .. } => "opaque",
        Datatype::Reference { .. } => "reference",
        Datatype::Bitfield { .. } => "bitfield",
    }
}

/// One value of a numeric type from its bytes (in the type's byte order) as `f64`; `None`
/// for other types or a wrong byte count. Integers beyond 2⁵³ round, which no frame index,
/// count or coordinate reaches.
pub fn number(dt: &Datatype, b: &[u8]) -> Option<f64> {
    use hdf5_reader::ByteOrder::{BigEndian, LittleEndian};
    let le = |order: &hdf5_reader::ByteOrder, b: &[u8]| -> Option<[u8; 8]> {
        if b.len() > 8 {
            return None;
        }
        let mut w = [0u8; 8];
        match order {
            LittleEndian => w[..b.len()].copy_from_slice(b),
            BigEndian => b.iter().rev().enumerate().for_each(|(i, &x)| w[i] = x),
        }
        Some(w)
    };
    match dt {
        Datatype::FloatingPoint {
            size: 8,
            byte_order,
        } if b.len() == 8 => Some(f64::from_le_bytes(le(byte_order, b)?)),
        Datatype::FloatingPoint {
            size: 4,
            byte_order,
        } if b.len() == 4 => {
            let w = le(byte_order, b)?;
            Some(f32::from_le_bytes([w[0], w[1], w[2], w[3]]) as f64)
        }
        Datatype::FixedPoint {
            size,
            signed,
            byte_order,
        } if b.len() == *size as usize => {
            let w = le(byte_order, b)?;
            let u = u64::from_le_bytes(w);
            let bits = 8 * b.len() as u32;
            Some(if *signed && bits < 64 && u >> (bits - 1) & 1 == 1 {
                (u as i64 - (1i64 << bits)) as f64
            } else if *signed {
                u as i64 as f64
            } else {
                u as f64
            })
        }
        Datatype::Bitfield { size, byte_order } if b.len() == *size as usize => {
            Some(u64::from_le_bytes(le(byte_order, b)?) as f64)
        }
        Datatype::Enum { base, .. } => number(base, b),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hdf5_reader::ByteOrder;

    #[test]
    fn numbers_decode_in_both_byte_orders() {
        let i16be = Datatype::FixedPoint {
            size: 2,
            signed: true,
            byte_order: ByteOrder::BigEndian,
        };
        assert_eq!(number(&i16be, &[0xFF, 0xFE]), Some(-2.0));
        let u32le = Datatype::FixedPoint {
            size: 4,
            signed: false,
            byte_order: ByteOrder::LittleEndian,
        };
        assert_eq!(number(&u32le, &[1, 0, 0, 0x80]), Some(2147483649.0));
        let f32be = Datatype::FloatingPoint {
            size: 4,
            byte_order: ByteOrder::BigEndian,
        };
        assert_eq!(number(&f32be, &1.5f32.to_be_bytes()), Some(1.5));
        let i64le = Datatype::FixedPoint {
            size: 8,
            signed: true,
            byte_order: ByteOrder::LittleEndian,
        };
        assert_eq!(number(&i64le, &(-1i64).to_le_bytes()), Some(-1.0));
        assert_eq!(number(&i64le, &[0; 4]), None);
    }
}
