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
//! Each record is handed to a [`Rows`] sink; its fields live in one buffer reused for every
//! record, so a row costs no allocation.

use crate::error::{Error, Result};

/// A sink of CSV records.
pub(super) trait Rows {
    /// One record, starting on 1-based `line`.
    fn row(&mut self, line: usize, record: &Record) -> Result<()>;
}

/// One CSV record: its unescaped fields, back to back, and where each ends.
pub(super) struct Record {
    data: Vec<u8>,
    ends: Vec<usize>,
    len: usize,
}

impl Record {
    /// Field `i`, trimmed of ASCII white space (`None` past the last field).
    pub(super) fn get(&self, i: usize) -> Option<&[u8]> {
        if i >= self.len {
            return None;
        }
        let start = if i == 0 { 0 } else { self.ends[i - 1] };
        Some(self.data[start..self.ends[i]].trim_ascii())
    }

    /// Field `i` as text (`""` past the last field; the callers validate UTF-8 separately).
    pub(super) fn text(&self, i: usize) -> &str {
        std::str::from_utf8(self.get(i).unwrap_or(b"")).unwrap_or("")
    }

    /// The number of fields.
    pub(super) fn len(&self) -> usize {
        self.len
    }

    /// True when every field is empty after trimming (a row of bare commas).
    pub(super) fn is_blank(&self) -> bool {
        (0..self.len).all(|i| self.get(i).is_some_and(<[u8]>::is_empty))
    }
}

/// The incremental CSV reader feeding a [`Rows`] sink.
pub(super) struct Records<S> {
    core: csv_core::Reader,
    record: Record,
    out: usize,
    /// Current line: 1 + the `\n` bytes consumed so far.
    line: usize,
    /// Line of the record being read; `None` between records.
    start: Option<usize>,
    fields: Option<usize>,
    file: String,
    /// The sink, fed every complete record.
    pub(super) sink: S,
}

impl<S: Rows> Records<S> {
    pub(super) fn new(file: &str, sink: S) -> Self {
        Records {
            core: csv_core::Reader::new(),
            record: Record { data: vec![0; 1024], ends: vec![0; 16], len: 0 },
            out: 0,
            line: 1,
            start: None,
            fields: None,
            file: file.to_string(),
            sink,
        }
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
                let skip = input.iter().take_while(|b| matches!(b, b'\r' | b'\n')).count();
                self.line += newlines(&input[..skip]);
                input = &input[skip..];
                if input.is_empty() && !eof {
                    return Ok(());
                }
                self.start = Some(self.line);
            }
            let rec = &mut self.record;
            let (res, nin, nout, nend) = self.core.read_record(input, &mut rec.data[self.out..], &mut rec.ends[rec.len..]);
            self.line += newlines(&input[..nin]);
            input = &input[nin..];
            self.out += nout;
            rec.len += nend;
            match res {
                R::InputEmpty | R::End => return Ok(()),
                R::OutputFull => rec.data.resize(2 * rec.data.len(), 0),
                R::OutputEndsFull => rec.ends.resize(2 * rec.ends.len(), 0),
                R::Record => {
                    let line = self.start.take().unwrap_or(self.line);
                    let expected = *self.fields.get_or_insert(rec.len);
                    if rec.len != expected {
                        let message = format!("malformed CSV: a row of {} fields, the first row has {expected}", rec.len);
                        return Err(Error::Parse { file: self.file.clone(), line: Some(line), message });
                    }
                    let result = self.sink.row(line, &self.record);
                    (self.out, self.record.len) = (0, 0);
                    result?;
                }
            }
        }
    }
}

fn newlines(bytes: &[u8]) -> usize {
    bytes.iter().filter(|&&b| b == b'\n').count()
}
