//! Reading one midline file from byte chunks, so that its text is never whole in memory.
//!
//! [`Reader::push`] takes the file's bytes in chunks of any size (a chunk may cut a UTF-8
//! character, a CSV record, a CRLF or the byte order mark), [`Reader::finish`] gives what
//! [`super::read_bytes`] gives for the whole file, bit for bit: `read_bytes` *is* this reader
//! fed one chunk. The first [`sniff::PROBE`] bytes (after any white space) are held until
//! they tell the file's kind and format; long CSV and DeepLabCut CSV are then parsed as the
//! chunks arrive (`super::records`), everything else (zip archives, WCON, geophase JSON) is
//! gathered and read whole at the end.
//!
//! Errors keep the whole-file precedence: what the file is (empty, an image, binary) first,
//! then text that is not UTF-8 anywhere in the file, then the first parse error. So a parse
//! error is held until the end while the remaining chunks are still checked for UTF-8.
//!
//! Memory is bounded by [`Limits`]: a file that its head shows to be no midline file (an
//! image, binary data) and a file past a limit (read whole and larger than
//! [`Limits::whole`], or a CSV record or cell count past its limit) are refused at once:
//! the reader keeps nothing more and [`Reader::wants_more`] turns false, so that the caller
//! stops reading (an endless stream such as `/dev/zero` ends there). These refusals come
//! before any other error. A size given in advance ([`Reader::expect`]) refuses a file read
//! whole before its bytes are read, and sizes its buffer exactly.

use super::csv::LongCsv;
use super::dlc::Dlc;
use super::limits::{size, too_large, Limits, LIMITS};
use super::records::Records;
use super::sniff::{self, Kind};
use super::{read_whole, Format, Loaded, ReadOptions};
use crate::error::{Error, Result};

/// What is done with the bytes. The parsers are boxed: they hold their read buffers and
/// record state (about 1 kB), which the waiting modes need not carry.
enum Mode {
    /// Holding the head until it tells the format.
    Head,
    /// Gathering the whole file (zip, WCON, JSON, or a file refused by its head).
    Whole,
    /// Parsing long CSV as it arrives.
    Csv(Box<Records<LongCsv>>),
    /// Parsing DeepLabCut CSV as it arrives.
    Dlc(Box<Records<Dlc>>),
    /// Refused: the error, and nothing else kept.
    Refused(Box<Error>),
}

/// The chunked reader of one file.
pub struct Reader {
    file: String,
    format: Option<Format>,
    opts: ReadOptions,
    mode: Mode,
    /// The head (modes Head and Whole: every byte so far).
    bytes: Vec<u8>,
    /// Head length at which the format is looked for next.
    next_look: usize,
    utf8: Utf8,
    /// The first parse error, reported at the end unless the text is not UTF-8.
    error: Option<Error>,
    /// Bytes pushed so far, and the count at which memory is next reserved.
    pushed: usize,
    next_reserve: usize,
    limits: Limits,
    /// The file's size, when the caller knows it.
    size: Option<u64>,
}

impl Reader {
    /// A reader of file `file` (the name is for messages and trial names).
    pub fn new(file: &str, format: Option<Format>, opts: &ReadOptions) -> Self {
        Reader {
            file: file.to_string(),
            format,
            opts: opts.clone(),
            mode: Mode::Head,
            bytes: Vec::new(),
            next_look: LOOK,
            utf8: Utf8::default(),
            error: None,
            pushed: 0,
            next_reserve: RESERVE_FROM,
            limits: LIMITS,
            size: None,
        }
    }

    /// The same reader under `limits` instead of [`LIMITS`].
    pub fn limited(mut self, limits: &Limits) -> Self {
        self.limits = *limits;
        self
    }

    /// The file will be `bytes` long (from the file system or the page's `File`): a file read
    /// whole is refused before its bytes are read when it is larger than [`Limits::whole`].
    pub fn expect(&mut self, bytes: u64) {
        self.size = Some(bytes);
        if matches!(self.mode, Mode::Whole) {
            self.gather(&[]);
        }
    }

    /// False once the file is refused: the rest of its bytes would change nothing.
    pub fn wants_more(&self) -> bool {
        !matches!(self.mode, Mode::Refused(_))
    }

    /// Takes the next chunk of the file's bytes.
    pub fn push(&mut self, chunk: &[u8]) {
        if !self.wants_more() {
            return;
        }
        self.pushed += chunk.len();
        if self.pushed >= self.next_reserve {
            // The frames read from these bytes take about as many bytes again: ask the
            // allocator for them at once. In wasm each growth of the memory is a step of the
            // JS engine's memory accounting (a garbage collection in V8), so growing in a few
            // large steps instead of thousands of 64 KiB pages saves most of the reading time.
            // Untouched pages are not resident, so this costs no memory; when the memory cannot
            // grow that far, nothing is reserved and the frames ask for it as they come.
            let mut reserve = Vec::<u8>::new();
            if reserve.try_reserve_exact(self.pushed).is_ok() {
                drop(std::hint::black_box(reserve));
            }
            self.next_reserve = 2 * self.pushed;
        }
        match self.mode {
            Mode::Head => {
                // A first chunk that is long enough is looked at where it is, not copied.
                let direct = self.bytes.is_empty() && chunk.len() >= LOOK;
                if !direct {
                    self.bytes.extend_from_slice(chunk);
                    if self.bytes.len() < self.next_look {
                        return;
                    }
                }
                let head = if direct { chunk } else { &self.bytes };
                self.next_look = head.len() + LOOK;
                // White space past the look limit leaves the file to be read whole.
                let decided = match self.decide(head) {
                    None if head.len() >= LOOK_LIMIT => Some(Mode::Whole),
                    d => d,
                };
                match decided {
                    Some(Mode::Whole) => {
                        self.mode = Mode::Whole;
                        if direct {
                            self.gather(chunk);
                        } else {
                            self.gather(&[]);
                        }
                    }
                    None if direct => self.bytes.extend_from_slice(chunk),
                    None | Some(Mode::Head) => {}
                    Some(Mode::Refused(e)) => self.refuse(*e),
                    Some(mode) => {
                        self.mode = mode;
                        if direct {
                            self.start(chunk);
                        } else {
                            let head = std::mem::take(&mut self.bytes);
                            self.start(&head);
                        }
                    }
                }
            }
            Mode::Whole => self.gather(chunk),
            Mode::Csv(_) | Mode::Dlc(_) => self.parse(chunk),
            Mode::Refused(_) => {}
        }
    }

    /// Keeps `chunk` of a file read whole, or refuses the file once it is (or will be, by
    /// its expected size) larger than [`Limits::whole`].
    fn gather(&mut self, chunk: &[u8]) {
        let held = self.bytes.len() + chunk.len();
        let total = self.size.map_or(held as u64, |s| s.max(held as u64));
        if total > self.limits.whole as u64 {
            let limit = size(self.limits.whole as u64);
            let what = format!(
                "{}more than {limit}, the most a file read whole (WCON, JSON, zip archives, HDF5) \
                 may hold (long CSV and DeepLabCut CSV are read as a stream)",
                self.size
                    .map_or(String::new(), |s| format!("{}, ", size(s)))
            );
            return self.refuse(too_large(&self.file, None, what));
        }
        if let Some(s) = self.size {
            // Known size: one allocation of exactly the file (no doubling on growth).
            let want = (s as usize).saturating_sub(self.bytes.len());
            if self.bytes.capacity() - self.bytes.len() < want {
                self.bytes.reserve_exact(want);
            }
        }
        self.bytes.extend_from_slice(chunk);
    }

    /// Refuses the file with `e`, keeping nothing of it.
    fn refuse(&mut self, e: Error) {
        self.bytes = Vec::new();
        self.mode = Mode::Refused(Box::new(e));
    }

    /// The file's trials, as [`super::read_bytes`] reads them.
    pub fn finish(self) -> Result<Vec<Loaded>> {
        if let Mode::Refused(e) = &self.mode {
            return Err(e.as_ref().clone());
        }
        // Modes Head and Whole check nothing as bytes arrive: these two are for Csv and Dlc.
        if self.utf8.error.is_some() || self.utf8.pending.is_some() {
            return Err(self.utf8.fail(&self.file));
        }
        if let Some(e) = self.error {
            return Err(e);
        }
        match self.mode {
            Mode::Head | Mode::Whole if sniff::kind(&self.bytes) == Kind::Hdf5 => {
                super::read_hdf5(&self.file, self.bytes, &self.opts).map(|l| vec![l])
            }
            Mode::Head | Mode::Whole => read_whole(
                &self.file,
                &self.bytes,
                self.format,
                &self.opts,
                &self.limits,
                true,
            ),
            Mode::Csv(r) => {
                let (trials, units) = r.finish()?.finish()?;
                Ok(vec![Loaded::text(trials, Format::Csv, units)])
            }
            Mode::Dlc(r) => Ok(vec![r.finish()?.finish()?]),
            Mode::Refused(e) => Err(*e),
        }
    }

    /// How to read the file, from its head: `None` while the head cannot tell yet.
    fn decide(&self, head: &[u8]) -> Option<Mode> {
        let body = sniff::strip_bom(head);
        if body.len() < sniff::PROBE {
            return None;
        }
        let text = match sniff::kind(head) {
            Kind::Empty => return None,
            // The head is at least the probe, so it tells what the whole file would.
            Kind::Foreign(what) => {
                return Some(Mode::Refused(Box::new(Error::NotMidline {
                    file: self.file.clone(),
                    what: what.to_string(),
                })))
            }
            Kind::Zip | Kind::Hdf5 => return Some(Mode::Whole),
            Kind::Text => {
                let probe = &body[..body.len().min(LOOK_LIMIT)];
                match std::str::from_utf8(probe) {
                    Ok(t) => t,
                    Err(e) if e.error_len().is_none() => {
                        std::str::from_utf8(&probe[..e.valid_up_to()]).ok()?
                    }
                    // Not UTF-8: read whole, which says so.
                    Err(_) => return Some(Mode::Whole),
                }
            }
        };
        if text.trim_start_matches('\u{feff}').trim_start().len() < sniff::PROBE {
            return None; // more white space than the probe: not yet known
        }
        Some(
            match self
                .format
                .unwrap_or_else(|| Format::detect(&self.file, text))
            {
                Format::Csv => Mode::Csv(Box::new(
                    Records::new(&self.file, LongCsv::new(&self.file, &self.opts))
                        .limited(&self.limits),
                )),
                Format::Dlc => Mode::Dlc(Box::new(
                    Records::new(&self.file, Dlc::new(&self.file, self.opts.min_likelihood))
                        .limited(&self.limits),
                )),
                Format::Wcon | Format::Json | Format::Hdf5(_) => Mode::Whole,
            },
        )
    }

    /// Starts parsing with the head.
    fn start(&mut self, head: &[u8]) {
        // One byte order mark belongs to the file, not to the text (as in `read_bytes`).
        self.utf8
            .check(&head[..head.len() - sniff::strip_bom(head).len()]);
        self.parse(sniff::strip_bom(head));
    }

    /// Checks and parses one chunk of CSV text.
    fn parse(&mut self, chunk: &[u8]) {
        self.utf8.check(chunk);
        if self.utf8.error.is_some() || self.error.is_some() {
            return;
        }
        let result = match &mut self.mode {
            Mode::Csv(r) => r.push(chunk),
            Mode::Dlc(r) => r.push(chunk),
            Mode::Head | Mode::Whole | Mode::Refused(_) => Ok(()),
        };
        match result {
            Err(e @ Error::TooLarge { .. }) => self.refuse(e),
            r => self.error = r.err(),
        }
    }
}

/// Head bytes gathered before the format is looked for (the probe, plus room for a byte
/// order mark and a character cut at the probe's end).
const LOOK: usize = sniff::PROBE + 8;

/// Head bytes looked at for the format (a longer run of white space at the start of a file
/// than this leaves the file to be read whole).
const LOOK_LIMIT: usize = 1 << 20;

/// Bytes pushed before memory is first reserved ahead (see [`Reader::push`]).
const RESERVE_FROM: usize = 8 << 20;

/// Incremental UTF-8 validation over chunks, with the whole-file error's line and byte.
#[derive(Default)]
struct Utf8 {
    /// `\n` bytes among them, before any error.
    newlines: usize,
    /// A character cut by the end of the last chunk: its bytes so far.
    pending: Option<Vec<u8>>,
    /// The first invalid byte: (1-based line, byte).
    error: Option<(usize, u8)>,
}

impl Utf8 {
    fn check(&mut self, mut chunk: &[u8]) {
        if self.error.is_some() {
            return;
        }
        if let Some(mut bytes) = self.pending.take() {
            // Complete the cut character from the chunk's first bytes, then check it whole.
            let need = utf8_width(bytes[0])
                .saturating_sub(bytes.len())
                .min(chunk.len());
            bytes.extend_from_slice(&chunk[..need]);
            chunk = &chunk[need..];
            match std::str::from_utf8(&bytes) {
                Ok(_) => {}
                Err(e) if e.error_len().is_none() => {
                    self.pending = Some(bytes);
                    return;
                }
                Err(_) => {
                    self.error = Some((1 + self.newlines, bytes[0]));
                    return;
                }
            }
        }
        match std::str::from_utf8(chunk) {
            Ok(_) => self.newlines += count_newlines(chunk),
            Err(e) => {
                let ok = e.valid_up_to();
                self.newlines += count_newlines(&chunk[..ok]);
                if e.error_len().is_none() {
                    self.pending = Some(chunk[ok..].to_vec());
                } else {
                    self.error = Some((1 + self.newlines, chunk[ok]));
                }
            }
        }
    }

    /// The error of text that is not UTF-8 (a character cut by the end of the file counts).
    fn fail(self, file: &str) -> Error {
        let (line, byte) = self
            .error
            .or_else(|| self.pending.map(|b| (1 + self.newlines, b[0])))
            .unwrap_or((1 + self.newlines, 0));
        Error::Parse {
            file: file.to_string(),
            line: Some(line),
            message: format!("not UTF-8 text (byte 0x{byte:02X}); save the file as UTF-8"),
        }
    }
}

/// Bytes of the UTF-8 character that starts with `lead` (1 for a byte that cannot start one).
fn utf8_width(lead: u8) -> usize {
    match lead {
        0xC0..=0xDF => 2,
        0xE0..=0xEF => 3,
        0xF0..=0xF7 => 4,
        _ => 1,
    }
}

fn count_newlines(bytes: &[u8]) -> usize {
    bytes.iter().filter(|&&b| b == b'\n').count()
}
