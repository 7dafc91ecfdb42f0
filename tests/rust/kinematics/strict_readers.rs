//! Readers that refuse what they would otherwise misread: a JSON key given twice (the last
//! would win), text in UTF-16 or UTF-32 (not binary data, and not silently mangled), and
//! DeepLabCut likelihoods that are all NaN or not probabilities.

use super::hostile::wave_csv;
use geophase::kinematics::{analyze, PcaOptions};

fn refused(name: &str, bytes: &[u8]) -> String {
    match analyze(
        &[(name.to_string(), bytes.to_vec())],
        &PcaOptions::default(),
    ) {
        Ok(_) => panic!("{name}: accepted"),
        Err(e) => {
            assert!(e.is_input_error(), "{name}: internal error: {e}");
            e.to_string()
        }
    }
}

/// A WCON file of one worm over `frames` frames with `units` as its units block text.
fn wcon(units: &str, frames: usize) -> String {
    let (mut t, mut x, mut y) = (Vec::new(), Vec::new(), Vec::new());
    for f in 0..frames {
        t.push(format!("{}", f as f64 * 0.1));
        let xs: Vec<String> = (0..12).map(|j| format!("{}", j as f64 / 11.0)).collect();
        let ys: Vec<String> = (0..12)
            .map(|j| {
                let s = j as f64 / 11.0;
                format!(
                    "{}",
                    0.1 * (std::f64::consts::TAU * s - 0.4 * f as f64).sin()
                )
            })
            .collect();
        x.push(format!("[{}]", xs.join(",")));
        y.push(format!("[{}]", ys.join(",")));
    }
    format!(
        "{{\n\"units\": {units},\n\"data\": [{{\"id\": \"1\", \"t\": [{}], \"x\": [{}], \"y\": [{}]}}]\n}}\n",
        t.join(","),
        x.join(","),
        y.join(",")
    )
}

const MM: &str = r#"{"t": "s", "x": "mm", "y": "mm"}"#;

#[test]
fn a_second_units_block_is_refused_with_both_lines() {
    // Without the check the second block (m) silently replaced the first (mm): lengths × 1000.
    let good = wcon(MM, 20);
    analyze(
        &[("w.wcon".into(), good.clone().into_bytes())],
        &PcaOptions::default(),
    )
    .unwrap();
    let twice = good.replacen(
        "\n\"data\"",
        "\n\"units\": {\"t\": \"s\", \"x\": \"m\", \"y\": \"m\"},\n\"data\"",
        1,
    );
    assert_eq!(
        refused("w.wcon", twice.as_bytes()),
        "w.wcon:3: duplicate key `units` in one object (first on line 2): the second would silently replace the first"
    );
}

#[test]
fn a_repeated_key_in_a_record_or_in_the_projects_json_is_refused() {
    let rec = wcon(MM, 20).replacen("\"id\": \"1\",", "\"id\": \"1\", \"id\": \"2\",", 1);
    let e = refused("r.wcon", rec.as_bytes());
    assert!(e.starts_with("r.wcon:3: duplicate key `id`"), "{e}");
    let json = "{\"format\": \"geophase-midlines/1\",\n\"trials\": [],\r\n\"trials\": []}";
    let e = refused("g.json", json.as_bytes());
    assert!(
        e.starts_with("g.json:3: duplicate key `trials` in one object (first on line 2)"),
        "{e}"
    );
}

#[test]
fn utf16_and_utf32_text_is_named_as_such() {
    let csv = wave_csv(10, 8);
    let le16: Vec<u8> = csv.encode_utf16().flat_map(u16::to_le_bytes).collect();
    let be16: Vec<u8> = csv.encode_utf16().flat_map(u16::to_be_bytes).collect();
    let le32: Vec<u8> = csv.chars().flat_map(|c| (c as u32).to_le_bytes()).collect();
    let bom16: Vec<u8> = [0xff, 0xfe]
        .into_iter()
        .chain(le16.iter().copied())
        .collect();
    for (name, bytes, what) in [
        ("a.csv", &le16, "UTF-16 (little-endian)"),
        ("b.csv", &be16, "UTF-16 (big-endian)"),
        ("c.csv", &le32, "UTF-32 (little-endian)"),
        ("d.csv", &bom16, "UTF-16 (little-endian)"),
    ] {
        assert_eq!(
            refused(name, bytes),
            format!("{name} is {what} text (save it as UTF-8), not a midline file")
        );
    }
}

/// A single-animal DeepLabCut CSV of 20 frames of 6 body parts, each likelihood `l(f, j)`.
fn dlc(l: impl Fn(usize, usize) -> String) -> String {
    let mut rows = [
        String::from("scorer"),
        String::from("bodyparts"),
        String::from("coords"),
    ];
    for j in 0..6 {
        for c in ["x", "y", "likelihood"] {
            rows[0].push_str(",net");
            rows[1].push_str(&format!(",p{j}"));
            rows[2].push_str(&format!(",{c}"));
        }
    }
    let mut text = rows.join("\n") + "\n";
    for f in 0..20 {
        text.push_str(&f.to_string());
        for j in 0..6 {
            let y = (0.9 * j as f64 - 0.5 * f as f64).sin();
            text.push_str(&format!(",{j},{y},{}", l(f, j)));
        }
        text.push('\n');
    }
    text
}

#[test]
fn dlc_likelihoods_all_nan_or_above_one_have_their_own_messages() {
    let fine = dlc(|_, _| "0.9".into());
    analyze(
        &[("ok.csv".into(), fine.into_bytes())],
        &PcaOptions::default(),
    )
    .unwrap();
    assert_eq!(
        refused("nan.csv", dlc(|_, _| "NaN".into()).as_bytes()),
        "nan.csv: every likelihood is NaN or empty (120 points): the file holds no point the network rated, so none can be used"
    );
    // Row 4 of the data (header 3 lines, frame 3 on line 7), body part p2.
    let high = dlc(|f, j| {
        if (f, j) == (3, 2) {
            "1.5".into()
        } else {
            "0.9".into()
        }
    });
    assert_eq!(
        refused("high.csv", high.as_bytes()),
        "high.csv:7: field `p2.likelihood`: 1.5 is not a likelihood (expected 0 to 1)"
    );
    let negative = dlc(|f, _| if f == 0 { "-0.1".into() } else { "0.9".into() });
    assert!(refused("neg.csv", negative.as_bytes()).contains("-0.1 is not a likelihood"));
    // Some NaN likelihoods are only missing points, as before.
    let some = dlc(|f, j| {
        if f == 5 && j == 0 {
            "NaN".into()
        } else {
            "0.9".into()
        }
    });
    let rep = analyze(
        &[("some.csv".into(), some.into_bytes())],
        &PcaOptions::default(),
    )
    .unwrap();
    assert_eq!(rep.frames_used, 19);
}

#[test]
fn json_errors_count_lone_cr_and_crlf_as_line_ends() {
    // The syntax error (`}` closing a list) is on line 3 in every line-end style.
    for end in ["\n", "\r\n", "\r"] {
        let text = [
            "{",
            "\"format\": \"geophase-midlines/1\",",
            "\"trials\": [}",
            "",
        ]
        .join(end);
        let e = refused("cr.json", text.as_bytes());
        assert!(
            e.starts_with("cr.json:3: invalid JSON (column 12): "),
            "{end:?}: {e}"
        );
        assert!(!e.contains(" at line "), "one position only: {e}");
    }
}
