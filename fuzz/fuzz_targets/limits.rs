//! Fuzz target: the chunked reader (`midline::stream::Reader`) under small limits
//! (`midline::limits`), so that the fuzzer reaches every refusal: bytes of a file read whole,
//! CSV record length and cell count, zip entries' declared and actual ratio and total, binary
//! heads. Byte 0–1 choose the chunk size; byte 2 whether the rest is cycled past the 8 kiB head
//! (below it the format is only decided at the end, so the streaming limits need longer
//! files). Checked: no panic, no internal error; a reader that wants no more bytes ends in an
//! error; and the outcome (trials or message, through `{:?}`) is the same in any chunking as
//! in one chunk.
#![no_main]
use geophase::kinematics::midline::limits::{Limits, LIMITS};
use geophase::kinematics::midline::stream::Reader;
use geophase::kinematics::midline::ReadOptions;

/// Small enough for 8–21 kB inputs to cross each one, or not.
const SMALL: Limits = Limits {
    whole: 12 << 10,
    record: 200,
    cells: 3000,
    zip_ratio: 4,
    ..LIMITS
};

/// The outcome of reading `file` in chunks of `chunk` bytes, and whether the reader asked
/// to stop before the end.
fn read(file: &[u8], chunk: usize) -> (String, bool) {
    let opts = ReadOptions {
        min_likelihood: 0.6,
        ..Default::default()
    };
    let mut r = Reader::new("fuzz.input", None, &opts).limited(&SMALL);
    for c in file.chunks(chunk.max(1)) {
        if !r.wants_more() {
            break;
        }
        r.push(c);
    }
    let stopped = !r.wants_more();
    let out = r.finish();
    if let Err(e) = &out {
        assert!(e.is_input_error(), "internal error on input: {e}");
    }
    (format!("{out:?}"), stopped)
}

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let [a, b, c, rest @ ..] = data else {
        return;
    };
    let chunk = 1 + ((usize::from(*a) << 8) | usize::from(*b)) % 2048;
    let file: Vec<u8> = if c & 1 == 1 && !rest.is_empty() {
        rest.iter()
            .copied()
            .cycle()
            .take(8400 + usize::from(*c) * 50)
            .collect()
    } else {
        rest.to_vec()
    };
    let (whole, _) = read(&file, file.len());
    let (cut, stopped) = read(&file, chunk);
    assert_eq!(whole, cut, "chunks of {chunk} bytes");
    if stopped {
        assert!(cut.starts_with("Err("), "stopped without an error: {cut}");
    }
});
