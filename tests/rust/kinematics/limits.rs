//! Bounded memory (`midline::limits`): a file past a reader's limit, a file that its head
//! shows to be binary, an endless stream and a zip bomb are refused, and the reader says at
//! once that it wants no more bytes, so that the caller stops reading. Most limits are
//! lowered here (`Reader::limited`) so that the tests hold kilobytes, not the real limits'
//! hundreds of megabytes; the 2 GiB zip entry is real (2 MB compressed, made by Python's zlib
//! at test time).

use geophase::kinematics::midline::limits::{Limits, LIMITS};
use geophase::kinematics::midline::stream::Reader;
use geophase::kinematics::midline::ReadOptions;
use std::process::Command;

/// A reader of `name` under `limits`.
fn reader(name: &str, limits: Limits) -> Reader {
    Reader::new(name, None, &ReadOptions::default()).limited(&limits)
}

/// Pushes `chunk` until the reader wants no more or `most` chunks went in: the chunks taken.
fn feed(r: &mut Reader, chunk: &[u8], most: usize) -> usize {
    let mut n = 0;
    while n < most && r.wants_more() {
        r.push(chunk);
        n += 1;
    }
    n
}

fn error(r: Reader) -> String {
    r.finish().map(|_| ()).unwrap_err().to_string()
}

/// A long CSV of `frames` frames of 12 points.
fn long_csv(frames: usize) -> String {
    let mut t = String::from("frame,point,x,y\n");
    for f in 0..frames {
        for j in 0..12 {
            t.push_str(&format!(
                "{f},{j},{:.3},{:.3}\n",
                j as f64 * 0.1,
                (j + f) as f64 * 0.01
            ));
        }
    }
    t
}

#[test]
fn an_endless_stream_of_zeros_is_refused_after_its_first_chunk() {
    // `pca /dev/zero`: NUL bytes in the probe are binary data, whatever follows.
    let mut r = reader("/dev/zero", LIMITS);
    assert_eq!(feed(&mut r, &[0u8; 1 << 16], 1000), 1);
    assert_eq!(error(r), "/dev/zero is binary data, not a midline file");
}

#[test]
fn an_image_cut_in_small_chunks_is_refused_once_the_probe_is_in() {
    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    png.resize(40_000, 7);
    let mut r = reader("a.png", LIMITS);
    // The probe (8192 bytes, + 8 for a cut character) is in after 82 chunks of 100 bytes.
    assert_eq!(feed_all(&mut r, &png, 100), 82);
    assert_eq!(error(r), "a.png is a PNG image, not a midline file");
}

#[test]
fn a_file_read_whole_past_the_limit_is_refused_when_it_crosses_it_or_when_its_size_is_known() {
    // A geophase JSON (read whole) of about 21 kB under a 16 kB limit.
    let frames: Vec<String> = (0..500)
        .map(|f| format!("{{\"frame\":{f},\"points\":[[0,0],[1,1],[2,2]]}}"))
        .collect();
    let json = format!(
        "{{\"format\":\"geophase-midlines\",\"frames\":[{}]}}",
        frames.join(",")
    );
    assert!(json.len() > 20_000);
    let limits = Limits {
        whole: 16_000,
        ..LIMITS
    };
    let mut r = reader("m.json", limits);
    let taken = feed_all(&mut r, json.as_bytes(), 1000);
    assert_eq!(taken, 17, "refused with the chunk that crosses 16 kB");
    let e = error(r);
    assert!(e.starts_with("m.json: more than 15.6 kiB, the most a file read whole (WCON, JSON, zip archives, HDF5) may hold"), "{e}");
    // Told the size first: refused as soon as the head shows the format (the probe).
    let mut r = reader("m.json", limits);
    r.expect(json.len() as u64);
    assert_eq!(feed_all(&mut r, json.as_bytes(), 1000), 9);
    let e = error(r);
    let shown = format!("{:.1} kiB", json.len() as f64 / 1024.0);
    assert!(
        e.starts_with(&format!("m.json: {shown}, more than 15.6 kiB, the most")),
        "{e}"
    );
}

/// Pushes `bytes` in chunks of `size` while the reader wants them: the chunks taken.
fn feed_all(r: &mut Reader, bytes: &[u8], size: usize) -> usize {
    let mut n = 0;
    for c in bytes.chunks(size) {
        if !r.wants_more() {
            break;
        }
        r.push(c);
        n += 1;
    }
    n
}

#[test]
fn streamed_csv_has_no_byte_limit_but_a_cell_limit() {
    let csv = long_csv(100); // 1200 rows of 4 cells, about 20 kB
    let small_whole = Limits {
        whole: 4_000,
        ..LIMITS
    };
    let mut r = reader("m.csv", small_whole);
    assert_eq!(
        feed_all(&mut r, csv.as_bytes(), 1000),
        csv.len().div_ceil(1000)
    );
    let trials = r.finish().unwrap();
    assert_eq!(trials[0].trials[0].frames.len(), 100);
    // 2000 cells: the header (4) and 499 rows (1996) fit; row 500, on line 501, crosses.
    let mut r = reader(
        "m.csv",
        Limits {
            cells: 2000,
            ..LIMITS
        },
    );
    feed_all(&mut r, csv.as_bytes(), 1000);
    assert!(!r.wants_more());
    let e = error(r);
    assert!(
        e.starts_with("m.csv:501: more than 2000 CSV cells, the most one file may hold"),
        "{e}"
    );
}

#[test]
fn an_endless_run_of_white_space_is_read_whole_and_refused_at_the_limit() {
    // Past the 1 MiB the head is looked at, the file is read whole, so the whole limit ends it.
    let mut r = reader(
        "blank",
        Limits {
            whole: 3 << 20,
            ..LIMITS
        },
    );
    let taken = feed(&mut r, &[b' '; 1 << 16], 1000);
    assert_eq!(taken, 49, "3 MiB = 48 chunks of 64 kiB; the 49th crosses");
    assert!(error(r).starts_with("blank: more than 3 MiB, the most a file read whole"));
}

#[test]
fn a_record_past_its_limit_ends_the_stream() {
    let mut r = reader(
        "wide.csv",
        Limits {
            record: 1000,
            ..LIMITS
        },
    );
    r.push(b"frame,point,x,y\n0,0,");
    // The format is known once the head holds the probe (8192 bytes, 32 chunks); the record
    // is past 1000 bytes by then, and the reader takes no more.
    let taken = feed(&mut r, &[b'7'; 256], 1000);
    assert_eq!(taken, 32);
    assert_eq!(
        error(r),
        "wide.csv:2: a CSV record longer than 1000 bytes, the most one record may hold"
    );
}

/// `segments` × 16 MiB of `unit` repeated, as one deflated entry `big.csv` (made by Python's
/// zlib; the test fails without python3, as the zipped-WCON tests do).
fn repeated_zip(unit: &[u8], segments: usize) -> Vec<u8> {
    let hex: String = unit.iter().map(|b| format!("{b:02x}")).collect();
    // Each 16 MiB block is deflated once and its compressed bytes repeated: after a full flush
    // the deflate stream is byte-aligned and starts afresh, so each copy inflates to the same
    // block. The CRC is computed over the real bytes, so the archive is valid.
    let script = r#"
import sys, zlib, struct
unit, segments = bytes.fromhex(sys.argv[1]), int(sys.argv[2])
block = (unit * (1 << 24))[: 1 << 24]
c = zlib.compressobj(9, zlib.DEFLATED, -15)
seg = c.compress(block) + c.flush(zlib.Z_FULL_FLUSH)
data = seg * segments + c.flush()
crc = 0
for _ in range(segments):
    crc = zlib.crc32(block, crc)
size, name = segments << 24, b"big.csv"
local = struct.pack("<IHHHHHIIIHH", 0x04034B50, 20, 0, 8, 0, 0, crc, len(data), size, len(name), 0) + name
central = struct.pack("<IHHHHHHIIIHHHHHII", 0x02014B50, 20, 20, 0, 8, 0, 0, crc, len(data), size, len(name), 0, 0, 0, 0, 0, 0) + name
end = struct.pack("<IHHHHIIH", 0x06054B50, 0, 0, 1, 1, len(central), len(local) + len(data), 0)
sys.stdout.buffer.write(local + data + central + end)
"#;
    let out = Command::new("python3")
        .args(["-c", script, &hex, &segments.to_string()])
        .output()
        .expect("python3 makes the test archive");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

fn read_zip(zip: &[u8], limits: Limits) -> String {
    let mut r = reader("z.zip", limits);
    r.push(zip);
    error(r)
}

#[test]
fn a_2_gib_zip_entry_is_refused_from_its_header_before_it_is_inflated() {
    // 2 GiB of zeros, and 2 GiB of one CSV row, deflate to about 2 MB each (~1000 : 1):
    // the central directory's sizes say so, over the 250 : 1 allowed.
    for unit in [&b"\0"[..], b"0,0,0,0\n"] {
        let zip = repeated_zip(unit, 128);
        assert!(zip.len() < 3 << 20, "2 GiB deflate to about 2 MB");
        assert_eq!(
            read_zip(&zip, LIMITS),
            "z.zip: zip entry `big.csv` would inflate to 2 GiB, more than 250 times its compressed size (a zip bomb?)"
        );
    }
}

#[test]
fn zip_entries_are_capped_together_and_named_binary_from_their_first_bytes() {
    // With a ratio that lets 16 MiB of one row through, the total cap (2 MiB) speaks; with both
    // out of the way the entry is read (and refused as CSV without a header it understands).
    let rows = repeated_zip(b"0,0,0,0\n", 1);
    let open = Limits {
        zip_ratio: 1 << 20,
        ..LIMITS
    };
    let e = read_zip(
        &rows,
        Limits {
            whole: 2 << 20,
            ..open
        },
    );
    assert_eq!(
        e,
        "z.zip: zip entry `big.csv` inflates past 2 MiB, the most an archive may hold uncompressed"
    );
    let e = read_zip(&rows, open);
    assert!(!e.contains("inflates"), "{e}");
    // 16 MiB of zeros: binary from its first 8 kiB (its first 64 kiB step), not inflated further.
    assert_eq!(
        read_zip(&repeated_zip(b"\0", 1), open),
        "z.zip is binary data, not a midline file"
    );
}
