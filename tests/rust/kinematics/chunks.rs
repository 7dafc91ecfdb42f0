//! Chunked reading (`midline::stream::Reader`): a file pushed in pieces of any size gives
//! exactly what `read_bytes` gives for the whole file (which is the same reader fed one
//! chunk): the same trials bit for bit (compared through `{:?}`, which prints every f64
//! exactly), the same units and counts, and for bad input the same message and line. The
//! files are longer than the format probe (8 KB), so most of their bytes are parsed as
//! they arrive, and they hold what a cut can break: a byte order mark, CRLF line ends,
//! two- and three-byte UTF-8 characters, a quoted field, and rows of one frame that are not
//! adjacent.

use geophase::kinematics::midline::{dlc, read_bytes, stream::Reader, Format, ReadOptions};
use geophase::kinematics::SplitMix;

/// A long CSV (BOM, CRLF) of two trials named with multi-byte characters, one quoted; frame 3
/// of trial `é` is split (two of its rows at the end of the file) and frame 5 lists its
/// points tail first; one cell is `NaN`.
fn long_csv() -> Vec<u8> {
    let mut rows = Vec::new();
    for (trial, shown) in [("é", "é"), ("日本", "\"日本\"")] {
        for f in 0..30 {
            let order: Vec<usize> = if f == 5 {
                (0..12).rev().collect()
            } else {
                (0..12).collect()
            };
            for j in order {
                let x = j as f64 * 0.1 + f as f64 * 1e-3;
                let y = (0.5 * j as f64 + 0.2 * f as f64).sin() * 0.05;
                let y = if (f, j) == (7, 4) {
                    "NaN".to_string()
                } else {
                    format!("{y:.9}")
                };
                rows.push(((trial, f, j), format!("{shown},{f},{j},{x:.6},{y}\r\n")));
            }
        }
    }
    let late: Vec<String> = rows
        .iter()
        .filter(|(k, _)| k.0 == "é" && k.1 == 3 && k.2 >= 10)
        .map(|r| r.1.clone())
        .collect();
    let mut text = String::from("\u{feff}trial,frame,point,x_mm,y_mm\r\n");
    rows.iter()
        .filter(|(k, _)| !(k.0 == "é" && k.1 == 3 && k.2 >= 10))
        .for_each(|r| text.push_str(&r.1));
    late.iter().for_each(|r| text.push_str(r));
    text.into_bytes()
}

/// A single-animal DeepLabCut CSV (BOM, CRLF) of 200 frames, 5 body parts with likelihoods.
fn dlc_csv() -> Vec<u8> {
    let parts = ["kopf", "hals", "rücken", "schwanz", "spitze"];
    let mut text = String::from("\u{feff}scorer");
    let mut bp = String::from("bodyparts");
    let mut co = String::from("coords");
    for p in parts {
        for c in ["x", "y", "likelihood"] {
            text.push_str(",DLC_resnet50_µ");
            bp.push_str(&format!(",{p}"));
            co.push_str(&format!(",{c}"));
        }
    }
    text.push_str(&format!("\r\n{bp}\r\n{co}\r\n"));
    for f in 0..200 {
        text.push_str(&f.to_string());
        for j in 0..parts.len() {
            let l = if (f + j) % 17 == 0 { 0.3 } else { 0.97 };
            text.push_str(&format!(
                ",{:.4},{:.4},{l}",
                10.0 * j as f64 + 0.01 * f as f64,
                (0.3 * (j + f) as f64).sin()
            ));
        }
        text.push_str("\r\n");
    }
    text.into_bytes()
}

/// The reader options of the `pca` command's defaults (DeepLabCut's likelihood cutoff).
fn opts() -> ReadOptions {
    ReadOptions {
        min_likelihood: dlc::DEFAULT_MIN_LIKELIHOOD,
        ..Default::default()
    }
}

/// `bytes` pushed in pieces ending at `cuts` (increasing positions), as text for comparison.
fn chunked(bytes: &[u8], cuts: &[usize]) -> String {
    let mut reader = Reader::new("f.csv", None, &opts());
    let mut from = 0;
    for &c in cuts.iter().chain(std::iter::once(&bytes.len())) {
        reader.push(&bytes[from..c]);
        from = c;
    }
    format!("{:?}", reader.finish())
}

fn whole(bytes: &[u8]) -> String {
    format!("{:?}", read_bytes("f.csv", bytes, None, &opts()))
}

/// Cuts every `size` bytes.
fn every(size: usize, len: usize) -> Vec<usize> {
    (1..).map(|k| k * size).take_while(|&c| c < len).collect()
}

/// `count` random cut lists (1 to 40 cuts each), seeded.
fn random_cuts(len: usize, count: usize) -> Vec<Vec<usize>> {
    let mut rng = SplitMix::new(10);
    (0..count)
        .map(|_| {
            let k = 1 + (rng.next_u64() % 40) as usize;
            let mut cuts: Vec<usize> = (0..k)
                .map(|_| (rng.next_u64() % len as u64) as usize)
                .collect();
            cuts.sort_unstable();
            cuts.dedup();
            cuts
        })
        .collect()
}

/// Positions after the head where a cut splits the needle after its first byte.
fn inside(bytes: &[u8], needle: &[u8]) -> Vec<usize> {
    (9000..bytes.len() - needle.len())
        .filter(|&i| bytes[i..].starts_with(needle))
        .map(|i| i + 1)
        .take(3)
        .collect()
}

fn same_at_every_split(bytes: &[u8]) {
    let want = whole(bytes);
    for size in [1, 2, 3, 5, 7, 64, 1000, 8191, 8192, 8193, 8200] {
        assert_eq!(
            chunked(bytes, &every(size, bytes.len())),
            want,
            "chunks of {size} bytes"
        );
    }
    for cuts in random_cuts(bytes.len(), 100) {
        assert_eq!(chunked(bytes, &cuts), want, "cuts at {cuts:?}");
    }
    // In the byte order mark, in a two- and a three-byte character, and between CR and LF.
    let special = [
        vec![1],
        vec![2],
        vec![1, 2],
        inside(bytes, "é".as_bytes()),
        inside(bytes, "日".as_bytes()),
        inside(bytes, b"\r\n"),
    ];
    for cuts in special {
        assert_eq!(chunked(bytes, &cuts), want, "cuts at {cuts:?}");
    }
}

#[test]
fn long_csv_in_chunks_of_any_size_reads_as_one_chunk() {
    let bytes = long_csv();
    assert!(bytes.len() > 20_000, "most of the file is past the probe");
    let one = read_bytes("f.csv", &bytes, None, &opts()).unwrap();
    // The file's facts, so that the comparison compares something: two trials of 30 frames
    // of 12 points, the unit from `x_mm`, frame 3 of `é` complete and frame 5 head first.
    assert_eq!(one.len(), 1);
    let (l, trials) = (&one[0], &one[0].trials);
    assert_eq!((l.format, l.units.as_deref()), (Format::Csv, Some("mm")));
    assert_eq!(
        trials.iter().map(|t| t.name.as_str()).collect::<Vec<_>>(),
        ["f.csv:é", "f.csv:日本"]
    );
    assert!(trials
        .iter()
        .all(|t| t.frames.len() == 30 && t.frames.iter().all(|f| f.points.len() == 12)));
    assert_eq!(trials[0].frames[3].points[11].map(|p| p[0]), Some(1.103));
    assert_eq!(trials[0].frames[5].points[0].map(|p| p[0]), Some(0.005));
    assert_eq!(trials[0].frames[7].points[4], None);
    same_at_every_split(&bytes);
}

#[test]
fn dlc_in_chunks_of_any_size_reads_as_one_chunk() {
    let bytes = dlc_csv();
    let one = read_bytes("f.csv", &bytes, None, &opts()).unwrap();
    assert_eq!(
        (one[0].format, one[0].trials[0].frames.len()),
        (Format::Dlc, 200)
    );
    // The generator's likelihood 0.3 where (f + j) % 17 == 0 is below the 0.6 cutoff.
    let low = (0..200)
        .flat_map(|f| (0..5).map(move |j| (f + j) % 17))
        .filter(|&r| r == 0)
        .count();
    assert_eq!(one[0].dropped_low_likelihood, low);
    same_at_every_split(&bytes);
}

#[test]
fn errors_in_chunks_name_the_same_line() {
    let good = long_csv();
    let text = String::from_utf8(good.clone()).unwrap();
    // A bad number on a CRLF line past the probe: line 601 is the 600th data row.
    let row = text.split("\r\n").nth(600).unwrap().to_string();
    let bad = text
        .replacen(&row, &row.replacen(",0.", ",zebra", 1), 1)
        .into_bytes();
    let want = whole(&bad);
    assert!(
        want.contains("line: Some(601)") && want.contains("zebra"),
        "{want}"
    );
    // A row of too few fields.
    let short = text.replacen(&row, "é,1,2", 1).into_bytes();
    assert!(
        whole(&short).contains("line: Some(601)") && whole(&short).contains("malformed CSV"),
        "{}",
        whole(&short)
    );
    // Not UTF-8 after a parse error: the file's encoding is reported first, with its line.
    let mut late = bad.clone();
    late.extend_from_slice(b"\xff\r\n");
    let not_utf8 = whole(&late);
    assert!(
        not_utf8.contains("not UTF-8 text (byte 0xFF)") && not_utf8.contains("line: Some(722)"),
        "{not_utf8}"
    );
    // A character cut by the end of the file.
    let mut cut = good.clone();
    cut.extend_from_slice(&"日".as_bytes()[..2]);
    assert!(
        whole(&cut).contains("not UTF-8 text (byte 0xE6)"),
        "{}",
        whole(&cut)
    );
    for bytes in [bad, short, late, cut] {
        let want = whole(&bytes);
        for size in [1, 7, 4096, 8192] {
            assert_eq!(
                chunked(&bytes, &every(size, bytes.len())),
                want,
                "chunks of {size} bytes"
            );
        }
        for cuts in random_cuts(bytes.len(), 20) {
            assert_eq!(chunked(&bytes, &cuts), want, "cuts at {cuts:?}");
        }
    }
}
