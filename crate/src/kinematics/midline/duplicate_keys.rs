//! Duplicate keys in JSON text. RFC 8259 §4 leaves an object with a repeated name undefined,
//! and `serde_json` keeps the last one, so a second `units` block would silently replace the
//! first (a body length of 1.09 mm read as 1000). The readers refuse such a file instead,
//! naming the key and the lines of both occurrences.
//!
//! The scan runs on text `serde_json` has already parsed, so it only has to follow strings,
//! objects and arrays. Names are compared after unescaping (`"\u0075nits"` is `units`). Lines
//! are 1-based; a line ends at LF, CRLF or a lone CR.

use std::collections::HashMap;

/// A key that an object holds twice.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Duplicate {
    /// The key, unescaped.
    pub key: String,
    /// Line of its first occurrence.
    pub first: usize,
    /// Line of the second.
    pub second: usize,
}

/// The first key (in text order of its second occurrence) repeated within one object of the
/// valid JSON `text`, or `None`.
pub fn first_duplicate(text: &str) -> Option<Duplicate> {
    let bytes = text.as_bytes();
    // Per open container: the keys seen so far with their lines (`None` for an array).
    let mut stack: Vec<Option<HashMap<String, usize>>> = Vec::new();
    let mut line = 1;
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'\n' => line += 1,
            b'\r' if bytes.get(i + 1) != Some(&b'\n') => line += 1,
            b'{' => stack.push(Some(HashMap::new())),
            b'[' => stack.push(None),
            b'}' | b']' => {
                stack.pop();
            }
            b'"' => {
                let end = string_end(bytes, i);
                if let Some(Some(keys)) = stack.last_mut() {
                    if is_key(bytes, end) {
                        let key = unescape(&text[i..end]);
                        if let Some(&first) = keys.get(&key) {
                            return Some(Duplicate {
                                key,
                                first,
                                second: line,
                            });
                        }
                        keys.insert(key, line);
                    }
                }
                i = end;
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    None
}

/// The 1-based line of byte `at` of `bytes`: 1 + the line ends (LF, CRLF, lone CR) before it.
pub fn lines_before(bytes: &[u8], at: usize) -> usize {
    let head = &bytes[..at.min(bytes.len())];
    1 + head
        .iter()
        .enumerate()
        .filter(|&(i, &b)| b == b'\n' || (b == b'\r' && bytes.get(i + 1) != Some(&b'\n')))
        .count()
}

/// The index just past the string that opens at `start` (JSON strings hold no raw line
/// breaks, so no line is skipped).
fn string_end(bytes: &[u8], start: usize) -> usize {
    let mut i = start + 1;
    while i < bytes.len() {
        match bytes[i] {
            b'\\' => i += 2,
            b'"' => return i + 1,
            _ => i += 1,
        }
    }
    bytes.len()
}

/// True if the string ending before `end` is an object's name: a colon follows it.
fn is_key(bytes: &[u8], end: usize) -> bool {
    bytes[end..]
        .iter()
        .find(|b| !b.is_ascii_whitespace())
        .is_some_and(|&b| b == b':')
}

/// The value of a JSON string literal (quotes included); the literal as written if it does not
/// read (it always does in text that parsed).
fn unescape(literal: &str) -> String {
    if !literal.contains('\\') {
        return literal[1..literal.len() - 1].to_string();
    }
    serde_json::from_str(literal).unwrap_or_else(|_| literal.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dup(text: &str) -> Option<(String, usize, usize)> {
        assert!(
            serde_json::from_str::<serde_json::Value>(text).is_ok(),
            "{text}"
        );
        first_duplicate(text).map(|d| (d.key, d.first, d.second))
    }

    #[test]
    fn a_repeated_key_is_found_with_both_lines() {
        let text = "{\n \"units\": {\"x\": \"mm\"},\n \"data\": [],\n \"units\": {\"x\": \"m\"}\n}";
        assert_eq!(dup(text), Some(("units".into(), 2, 4)));
    }

    #[test]
    fn the_same_key_in_different_objects_or_as_a_value_is_no_duplicate() {
        assert_eq!(dup(r#"{"a": {"x": 1}, "b": {"x": 2}}"#), None);
        assert_eq!(dup(r#"[{"x": 1}, {"x": 2}]"#), None);
        assert_eq!(dup(r#"{"x": "x", "y": ["x", "x"]}"#), None);
        assert_eq!(dup(r#"{"x": {"x": {"x": 1}}}"#), None);
    }

    #[test]
    fn nested_duplicates_escapes_and_tricky_strings() {
        assert_eq!(
            dup(r#"{"d": [{"id": 1, "id": 2}]}"#),
            Some(("id".into(), 1, 1))
        );
        // Escaped names compare by their value; braces and quotes inside strings are text.
        assert_eq!(
            dup(r#"{"units": 1, "\u0075nits": 2}"#),
            Some(("units".into(), 1, 1))
        );
        assert_eq!(
            dup(r#"{"a\"{": 1, "b": "}\":", "a\"{": 2}"#).unwrap().0,
            "a\"{"
        );
        assert_eq!(dup(r#"{"a\\": 1, "a": 2}"#), None);
    }

    #[test]
    fn lines_before_counts_every_kind_of_line_end() {
        let text = b"a\rb\r\nc\nd";
        assert_eq!(
            [0, 2, 5, 7, 8].map(|at| lines_before(text, at)),
            [1, 2, 3, 4, 4]
        );
    }

    #[test]
    fn lines_end_at_lf_crlf_and_lone_cr() {
        assert_eq!(
            dup("{\"a\": 1,\r\n\"b\": 2,\r\"a\": 3}"),
            Some(("a".into(), 1, 3))
        );
        assert_eq!(
            dup("{\r\r\n\n\"a\": 1, \"a\": 2}"),
            Some(("a".into(), 4, 4))
        );
    }
}
