//! CSV records from byte chunks, for the long CSV and DeepLabCut readers.
//!
//! The bytes are pushed in chunks of any size ([`Records::push`], then [`Records::finish`]);
//! csv_core's state machine carries a record (or a quoted field) that a chunk boundary cuts.
//! Dialect as the csv crate's defaults: `,` separated, `"` quoted, CR, LF or CRLF ends a
//! record, blank lines skipped; every record must have as many fields as the first one; cells
//! are trimmed of ASCII white space on access. A UTF-8 byte order mark at the very start is
//! dropped by csv_core when its first input holds it whole (the callers guarantee that).
//!
//! Line numbers are 1-based and count `\n` only, so that CRLF files number their lines as
//! editors do: a record's line is the line of its first byte that is not a line end.
//! Each record is handed to a [`Rows`] sink as a view ([`Record`]) of csv_core's output
//! buffer, reused for every record, or of the input itself, so a row costs no allocation.
//!
//! After the first record, a record whose line lies whole in the input and holds no `"` is
//! cut at its commas where it lies ([`Records::plain`]) instead of going byte by byte through
//! csv_core: csv_core reads such a line the same way (a quote is the only byte that makes a
//! field anything but the bytes between delimiters), and csv_core is between records before
//! and after it, so its state is untouched. The first record stays with csv_core, which
//! drops the byte order mark.
//!
//! A record longer than [`Limits::record`] bytes and a file of more than [`Limits::cells`]
//! cells are refused ([`super::limits`]) before the buffers grow past them.

use super::limits::{size, too_large, Limits, LIMITS};
use crate::error::{Error, Result};

/// A sink of CSV records.
pub(super) trait Rows {
    /// One record, starting on 1-based `line`.
    fn row(&mut self, line: usize, record: &Record) -> Result<()>;
}

/// One CSV record: its unescaped fields in `data`, field i ending at `ends[i]` and the next
/// one starting `gap` bytes later (0 for csv_core's output, fields back to back; 1 for a
/// plain line read where it lies, fields between commas).
pub(super) struct Record<'a> {
    data: &'a [u8],
    ends: &'a [usize],
    gap: usize,
}

impl Record<'_> {
    /// Field `i`, trimmed of ASCII white space (`None` past the last field).
    pub(super) fn get(&self, i: usize) -> Option<&[u8]> {
        let end = *self.ends.get(i)?;
        let start = if i == 0 {
            0
        } else {
            self.ends[i - 1] + self.gap
        };
        Some(self.data[start..end].trim_ascii())
    }

    /// Field `i` as text (`""` past the last field; the callers validate UTF-8 separately).
    pub(super) fn text(&self, i: usize) -> &str {
        std::str::from_utf8(self.get(i).unwrap_or(b"")).unwrap_or("")
    }

    /// The number of fields.
    pub(super) fn len(&self) -> usize {
        self.ends.len()
    }

    /// True when every field is empty after trimming (a row of bare commas).
    pub(super) fn is_blank(&self) -> bool {
        (0..self.len()).all(|i| self.get(i).is_some_and(<[u8]>::is_empty))
    }
}

/// csv_core's output buffers for the record being read: fields back to back in `data`,
/// their ends in `ends`, `len` of them so far.
struct Buffer {
    data: Vec<u8>,
    ends: Vec<usize>,
    len: usize,
}

/// The incremental CSV reader feeding a [`Rows`] sink.
pub(super) struct Records<S> {
    core: csv_core::Reader,
    record: Buffer,
    out: usize,
    /// Field ends of a plain line, within the line.
    cuts: Vec<usize>,
    /// Current line: 1 + the line ends consumed so far (`\r\n`, `\n` or a lone `\r`, as
    /// csv_core reads them).
    line: usize,
    /// Whether the last byte consumed was `\r` (a `\n` right after it ends no other line).
    after_cr: bool,
    /// Line of the record being read; `None` between records.
    start: Option<usize>,
    fields: Option<usize>,
    file: String,
    /// Whether quote-free lines bypass csv_core (off only to test that both agree).
    plain_lines: bool,
    /// Cells read so far, and the limits on them and on one record.
    cells: usize,
    limits: Limits,
    /// The sink, fed every complete record.
    pub(super) sink: S,
}

impl<S: Rows> Records<S> {
    pub(super) fn new(file: &str, sink: S) -> Self {
        Records {
            core: csv_core::Reader::new(),
            record: Buffer {
                data: vec![0; 1024],
                ends: vec![0; 16],
                len: 0,
            },
            out: 0,
            cuts: Vec::new(),
            line: 1,
            after_cr: false,
            start: None,
            fields: None,
            file: file.to_string(),
            plain_lines: true,
            cells: 0,
            limits: LIMITS,
            sink,
        }
    }

    /// The same reader under `limits` instead of [`LIMITS`].
    pub(super) fn limited(mut self, limits: &Limits) -> Self {
        self.limits = *limits;
        self
    }

    /// Reads the records that `chunk` completes.
    pub(super) fn push(&mut self, chunk: &[u8]) -> Result<()> {
        if chunk.is_empty() {
            return Ok(());
        }
        self.feed(chunk)
    }

    /// Reads the last record (one without a final line end) and returns the sink.
    pub(super) fn finish(mut self) -> Result<S> {
        self.feed(&[])?;
        Ok(self.sink)
    }

    /// One pass of csv_core over `input`; an empty input is the end of the data.
    fn feed(&mut self, mut input: &[u8]) -> Result<()> {
        use csv_core::ReadRecordResult as R;
        let eof = input.is_empty();
        loop {
            if self.start.is_none() {
                // csv_core skips line ends between records; skip them here, so that the
                // record's line is that of its first byte.
                let skip = input
                    .iter()
                    .take_while(|b| matches!(b, b'\r' | b'\n'))
                    .count();
                self.count_lines(&input[..skip]);
                input = &input[skip..];
                if input.is_empty() && !eof {
                    return Ok(());
                }
                if self.plain_lines && self.fields.is_some() {
                    if let Some(len) = self.plain(input) {
                        // The line and its line end are consumed.
                        let line = self.line;
                        self.count_lines(&input[..=len]);
                        let record = Record {
                            data: &input[..len],
                            ends: &self.cuts,
                            gap: 1,
                        };
                        Self::check_width(&self.file, &mut self.fields, line, &record)?;
                        self.cells =
                            Self::count_cells(&self.file, self.cells, &self.limits, line, &record)?;
                        self.sink.row(line, &record)?;
                        input = &input[len + 1..];
                        continue;
                    }
                }
                self.start = Some(self.line);
            }
            let rec = &mut self.record;
            let (res, nin, nout, nend) =
                self.core
                    .read_record(input, &mut rec.data[self.out..], &mut rec.ends[rec.len..]);
            self.count_lines(&input[..nin]);
            let rec = &mut self.record;
            input = &input[nin..];
            self.out += nout;
            rec.len += nend;
            if self.out.max(rec.len) > self.limits.record {
                // Refused before the buffers grow past the limit (a field is at least a byte).
                let line = self.start.unwrap_or(self.line);
                let what = format!(
                    "a CSV record longer than {}, the most one record may hold",
                    size(self.limits.record as u64)
                );
                return Err(too_large(&self.file, Some(line), what));
            }
            match res {
                R::InputEmpty | R::End => return Ok(()),
                R::OutputFull => rec.data.resize(2 * rec.data.len(), 0),
                R::OutputEndsFull => rec.ends.resize(2 * rec.ends.len(), 0),
                R::Record => {
                    let line = self.start.take().unwrap_or(self.line);
                    let record = Record {
                        data: &rec.data,
                        ends: &rec.ends[..rec.len],
                        gap: 0,
                    };
                    Self::check_width(&self.file, &mut self.fields, line, &record)?;
                    self.cells =
                        Self::count_cells(&self.file, self.cells, &self.limits, line, &record)?;
                    let result = self.sink.row(line, &record);
                    (self.out, rec.len) = (0, 0);
                    result?;
                }
            }
        }
    }

    /// Finds the end of the line at the start of `input`, cutting it at its commas into
    /// `self.cuts`, when it ends within `input` and holds no quote: returns the position of
    /// its line end (`None`: leave the line to csv_core). A line longer than
    /// [`Limits::record`] is left to csv_core too, which refuses it.
    fn plain(&mut self, input: &[u8]) -> Option<usize> {
        self.cuts.clear();
        for (i, &b) in input.iter().enumerate().take(self.limits.record) {
            match b {
                b',' => self.cuts.push(i),
                b'\n' | b'\r' => {
                    self.cuts.push(i);
                    return Some(i);
                }
                b'"' => return None,
                _ => {}
            }
        }
        None
    }

    /// Advances the line over `bytes`: CR, LF and CRLF each end one line, also when a CRLF is
    /// split between two chunks.
    fn count_lines(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.line += usize::from(b == b'\r' || (b == b'\n' && !self.after_cr));
            self.after_cr = b == b'\r';
        }
    }

    /// The cells read after `record` (on `line`), refused past [`Limits::cells`].
    fn count_cells(
        file: &str,
        cells: usize,
        limits: &Limits,
        line: usize,
        record: &Record,
    ) -> Result<usize> {
        let cells = cells + record.len();
        if cells > limits.cells {
            let what = format!(
                "more than {} CSV cells, the most one file may hold (split the recording into shorter files)",
                limits.cells
            );
            return Err(too_large(file, Some(line), what));
        }
        Ok(cells)
    }

    /// Refuses a record whose field count differs from the first record's.
    fn check_width(
        file: &str,
        fields: &mut Option<usize>,
        line: usize,
        record: &Record,
    ) -> Result<()> {
        let expected = *fields.get_or_insert(record.len());
        if record.len() != expected {
            let message = format!(
                "malformed CSV: a row of {} fields, the first row has {expected}",
                record.len()
            );
            return Err(Error::Parse {
                file: file.to_string(),
                line: Some(line),
                message,
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One record as (line, fields).
    type Row = (usize, Vec<Vec<u8>>);

    /// Collects every record.
    #[derive(Default)]
    struct Collect(Vec<Row>);

    impl Rows for Collect {
        fn row(&mut self, line: usize, record: &Record) -> Result<()> {
            self.0.push((
                line,
                (0..record.len())
                    .map(|i| record.get(i).unwrap_or(b"").to_vec())
                    .collect(),
            ));
            Ok(())
        }
    }

    /// The records of `text` pushed in chunks of `size` bytes (the first one holding a byte
    /// order mark whole, as the callers guarantee), with or without the plain-line path; an
    /// error as its text.
    fn records(
        text: &[u8],
        size: usize,
        plain_lines: bool,
    ) -> std::result::Result<Vec<Row>, String> {
        let mut r = Records::new("t.csv", Collect::default());
        r.plain_lines = plain_lines;
        let (head, rest) = text.split_at(size.max(3).min(text.len()));
        for chunk in std::iter::once(head).chain(rest.chunks(size)) {
            r.push(chunk).map_err(|e| e.to_string())?;
        }
        r.finish().map(|c| c.0).map_err(|e| e.to_string())
    }

    /// `text` read in chunks of `size` bytes under `limits`; the error as its text.
    fn limited(text: &[u8], size: usize, limits: Limits) -> std::result::Result<usize, String> {
        let mut r = Records::new("t.csv", Collect::default()).limited(&limits);
        for chunk in text.chunks(size) {
            r.push(chunk).map_err(|e| e.to_string())?;
        }
        r.finish().map(|c| c.0.len()).map_err(|e| e.to_string())
    }

    #[test]
    fn a_record_past_the_limit_is_refused_on_its_line_in_any_chunking() {
        // A 64-byte record limit: line 3 holds 100 bytes, on the plain path (a chunk holding
        // it whole) and through csv_core (chunks that cut it, or a quote in it).
        let limits = Limits {
            record: 64,
            ..LIMITS
        };
        let long = "9".repeat(100);
        for text in [
            format!("a,b\n1,2\n{long},3\n4,5\n"),
            format!("a,b\n1,2\n\"{long}\",3\n"),
        ] {
            for size in [1, 7, 64, 1000] {
                let e = limited(text.as_bytes(), size, limits).unwrap_err();
                assert_eq!(
                    e, "t.csv:3: a CSV record longer than 64 bytes, the most one record may hold",
                    "chunks of {size}"
                );
            }
        }
        // Records below the limit read as before.
        assert_eq!(limited(b"a,b\n1,2\n", 3, limits), Ok(2));
    }

    #[test]
    fn cells_past_the_limit_are_refused_at_the_record_that_crosses_it() {
        // Ten cells allowed: the header (2) and rows 2..=5 make 10, row 6 makes 12.
        let limits = Limits {
            cells: 10,
            ..LIMITS
        };
        let text = b"a,b\n1,2\n3,4\n5,6\n7,8\n9,10\n";
        assert_eq!(limited(&text[..text.len() - 5], 4, limits), Ok(5));
        let e = limited(text, 4, limits).unwrap_err();
        assert!(e.starts_with("t.csv:6: more than 10 CSV cells"), "{e}");
    }

    #[test]
    fn cr_lf_crlf_and_mixed_line_ends_each_end_one_line() {
        // Old Mac (CR), Unix (LF), Windows (CRLF) and a mix, also with a CRLF split between
        // chunks and a blank CR line: the records are on lines 1..=5 of what an editor shows.
        let texts: [&[u8]; 4] = [
            b"a,b\r1,2\r3,4\r\r5,6\r7,8",
            b"a,b\n1,2\n3,4\n\n5,6\n7,8\n",
            b"a,b\r\n1,2\r\n3,4\r\n\r\n5,6\r\n7,8\r\n",
            b"a,b\r1,2\n3,4\r\n\r5,6\n7,8",
        ];
        for text in texts {
            for plain in [true, false] {
                for size in 1..=text.len() {
                    let lines: Vec<usize> = records(text, size, plain)
                        .unwrap()
                        .iter()
                        .map(|r| r.0)
                        .collect();
                    assert_eq!(
                        lines,
                        [1, 2, 3, 5, 6],
                        "{:?} in chunks of {size}",
                        String::from_utf8_lossy(text)
                    );
                }
            }
        }
    }

    #[test]
    fn plain_lines_read_as_csv_core_reads_them() {
        // Each text mixes quote-free lines with what only csv_core reads: quoted fields (with
        // a delimiter, a doubled quote and a line end inside), a quote inside an unquoted
        // field, CR, LF and CRLF line ends, blank lines, padded and empty fields, a BOM, a
        // last line without a line end, and a row of the wrong width.
        let texts: [&[u8]; 7] = [
            b"\xef\xbb\xbfa,b,c\r\n1,2,3\r\n\r\n4, 5 ,6\r\n\"7,x\",8,\"9\"\"\"\r\n10,,\n,,\n",
            b"h1,h2\n1,\"two\nlines\"\n3,4\r5,6\n\n\n7,8",
            b"h1,h2\nx\"y,z\n1,2\r\n",
            b"a,b\n1,2\n3\n4,5\n",
            b"a,b\n1,2\n\"3\",4,5\n",
            b"a\n\n \n\t\nlast",
            b"only,a,header",
        ];
        for text in texts {
            let want = records(text, text.len(), false);
            assert!(
                want.as_ref().map_or(true, |r| !r.is_empty()),
                "the text gives records or an error"
            );
            for size in 1..=text.len() {
                assert_eq!(
                    records(text, size, true),
                    want,
                    "chunks of {size} bytes of {:?}",
                    String::from_utf8_lossy(text)
                );
            }
        }
        // The plain path's reading of the first text, so that the comparison compares something:
        // lines 1, 2, 4 and 5 (line 3 blank), the trimmed ` 5 `, the quoted fields unescaped.
        let got = records(texts[0], texts[0].len(), true).unwrap();
        let lines: Vec<usize> = got.iter().map(|r| r.0).collect();
        assert_eq!(lines, [1, 2, 4, 5, 6, 7]);
        assert_eq!(got[2].1, [b"4".to_vec(), b"5".to_vec(), b"6".to_vec()]);
        assert_eq!(got[3].1, [b"7,x".to_vec(), b"8".to_vec(), b"9\"".to_vec()]);
    }
}
