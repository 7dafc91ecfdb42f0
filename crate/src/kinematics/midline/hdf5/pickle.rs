//! A reader of Python pickles (protocols 0 and 1) that knows only the data opcodes: the
//! column labels that pandas stores in PyTables attributes (`non_index_axes`,
//! `values_block_0_kind`) are lists of tuples of strings, written with protocol 0.
//!
//! A pickle is a program for Python's unpickler: opcodes such as GLOBAL (`c`), REDUCE (`R`),
//! INST (`i`), OBJ (`o`) and BUILD (`b`) import and call arbitrary code. They are refused by
//! name here, as is every opcode not in [`decode`]'s list, so a file can only ever give data.
//! Opcodes (Python's `pickletools`): MARK `(`, STOP `.`, NONE `N`, INT `I`, LONG `L`, FLOAT
//! `F`, STRING `S`, UNICODE `V`, EMPTY_LIST `]`, LIST `l`, APPEND `a`, APPENDS `e`,
//! EMPTY_TUPLE `)`, TUPLE `t`, EMPTY_DICT `}`, DICT `d`, SETITEM `s`, SETITEMS `u`, PUT `p`,
//! GET `g`, POP `0`, BINPUT `q`, BINGET `h`. Values live in an arena so that a list stored in
//! the memo (PUT) and appended to afterwards is the same list when fetched (GET), as in Python.

use std::collections::HashMap;

/// A decoded value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// `None`.
    None,
    /// An integer (`I`, `L`; `I01`/`I00` are the booleans).
    Int(i64),
    /// A float.
    Float(f64),
    /// A string (str or bytes).
    Str(String),
    /// A list or a tuple.
    List(Vec<Value>),
    /// A dict, as its pairs in insertion order.
    Dict(Vec<(Value, Value)>),
}

/// Largest number of values a pickle may build, and deepest nesting of the result: the labels
/// of a table with 10⁵ columns fit many times over.
const MAX_VALUES: usize = 1 << 22;
const MAX_DEPTH: usize = 64;

enum Node {
    Leaf(Value),
    List(Vec<usize>),
    Dict(Vec<(usize, usize)>),
}

/// What a pickle opcode is, for the refusal of those that run code.
fn code_opcode(op: u8) -> Option<&'static str> {
    Some(match op {
        b'c' => "GLOBAL (imports a Python object)",
        b'R' => "REDUCE (calls a Python object)",
        b'i' => "INST (builds a Python object)",
        b'o' => "OBJ (builds a Python object)",
        b'b' => "BUILD (sets an object's state)",
        0x93 => "STACK_GLOBAL (imports a Python object)",
        0x81 | 0x92 => "NEWOBJ (builds a Python object)",
        b'P' | b'Q' => "PERSID (asks for an external object)",
        0x82..=0x84 => "EXT (imports a registered object)",
        _ => return None,
    })
}

/// Decodes `bytes` as a data-only pickle; the error says which opcode, where, and why.
pub fn decode(bytes: &[u8]) -> Result<Value, String> {
    let mut arena: Vec<Node> = Vec::new();
    let mut stack: Vec<usize> = Vec::new();
    let mut marks: Vec<usize> = Vec::new();
    let mut memo: HashMap<u64, usize> = HashMap::new();
    let mut at = 0;
    let line = |at: &mut usize| -> Result<&[u8], String> {
        let rest = &bytes[*at..];
        let n = rest
            .iter()
            .position(|&b| b == b'\n')
            .ok_or("a pickle argument lacks its newline")?;
        *at += n + 1;
        Ok(&rest[..n])
    };
    let push = |arena: &mut Vec<Node>, stack: &mut Vec<usize>, n: Node| -> Result<(), String> {
        if arena.len() >= MAX_VALUES {
            return Err(format!("more than {MAX_VALUES} values"));
        }
        arena.push(n);
        stack.push(arena.len() - 1);
        Ok(())
    };
    let since_mark =
        |stack: &mut Vec<usize>, marks: &mut Vec<usize>| -> Result<Vec<usize>, String> {
            let m = marks
                .pop()
                .ok_or("an opcode needs a MARK that is not there")?;
            Ok(stack.split_off(m.min(stack.len())))
        };
    while at < bytes.len() {
        let op = bytes[at];
        let pos = at;
        at += 1;
        if let Some(what) = code_opcode(op) {
            return Err(format!(
                "opcode {what} at byte {pos}: refused, only data is read from a pickle"
            ));
        }
        match op {
            b'.' => {
                let top = *stack.last().ok_or("STOP with nothing on the stack")?;
                return build(&arena, top, 0);
            }
            b'(' => marks.push(stack.len()),
            b'N' => push(&mut arena, &mut stack, Node::Leaf(Value::None))?,
            b'I' | b'L' => {
                let arg =
                    std::str::from_utf8(line(&mut at)?).map_err(|_| "an integer is not text")?;
                let digits = arg.trim_end_matches('L');
                let v = digits
                    .parse::<i64>()
                    .map_err(|_| format!("integer `{arg}` at byte {pos} is not an i64"))?;
                push(&mut arena, &mut stack, Node::Leaf(Value::Int(v)))?;
            }
            b'F' => {
                let arg = std::str::from_utf8(line(&mut at)?).map_err(|_| "a float is not text")?;
                let v = arg
                    .parse::<f64>()
                    .map_err(|_| format!("float `{arg}` at byte {pos}"))?;
                push(&mut arena, &mut stack, Node::Leaf(Value::Float(v)))?;
            }
            b'V' => {
                let s = raw_unicode_escape(line(&mut at)?)?;
                push(&mut arena, &mut stack, Node::Leaf(Value::Str(s)))?;
            }
            b'S' => {
                let s = quoted(line(&mut at)?)?;
                push(&mut arena, &mut stack, Node::Leaf(Value::Str(s)))?;
            }
            b']' | b')' => push(&mut arena, &mut stack, Node::List(Vec::new()))?,
            b'}' => push(&mut arena, &mut stack, Node::Dict(Vec::new()))?,
            b'l' | b't' => {
                let items = since_mark(&mut stack, &mut marks)?;
                push(&mut arena, &mut stack, Node::List(items))?;
            }
            b'd' => {
                let items = since_mark(&mut stack, &mut marks)?;
                let pairs = items.chunks_exact(2).map(|p| (p[0], p[1])).collect();
                push(&mut arena, &mut stack, Node::Dict(pairs))?;
            }
            b'a' => {
                let v = stack.pop().ok_or("APPEND on an empty stack")?;
                let list = *stack.last().ok_or("APPEND without a list")?;
                match &mut arena[list] {
                    Node::List(items) => items.push(v),
                    _ => return Err(format!("APPEND at byte {pos} to something not a list")),
                }
            }
            b'e' => {
                let items = since_mark(&mut stack, &mut marks)?;
                let list = *stack.last().ok_or("APPENDS without a list")?;
                match &mut arena[list] {
                    Node::List(l) => l.extend(items),
                    _ => return Err(format!("APPENDS at byte {pos} to something not a list")),
                }
            }
            b's' | b'u' => {
                let items = if op == b's' {
                    let v = stack.pop().ok_or("SETITEM on an empty stack")?;
                    let k = stack.pop().ok_or("SETITEM on an empty stack")?;
                    vec![k, v]
                } else {
                    since_mark(&mut stack, &mut marks)?
                };
                let dict = *stack.last().ok_or("SETITEM without a dict")?;
                match &mut arena[dict] {
                    Node::Dict(d) => d.extend(items.chunks_exact(2).map(|p| (p[0], p[1]))),
                    _ => return Err(format!("SETITEM at byte {pos} on something not a dict")),
                }
            }
            b'p' | b'g' => {
                let arg =
                    std::str::from_utf8(line(&mut at)?).map_err(|_| "a memo index is not text")?;
                let key = arg
                    .parse::<u64>()
                    .map_err(|_| format!("memo index `{arg}` at byte {pos}"))?;
                memo_op(op == b'p', key, &mut stack, &mut memo, pos)?;
            }
            b'q' | b'h' => {
                let key = *bytes.get(at).ok_or("a memo index is cut off")? as u64;
                at += 1;
                memo_op(op == b'q', key, &mut stack, &mut memo, pos)?;
            }
            b'0' => {
                stack.pop().ok_or("POP on an empty stack")?;
            }
            other => {
                return Err(format!(
                    "opcode 0x{other:02X} at byte {pos} is not a data opcode this reader knows"
                ))
            }
        }
    }
    Err("the pickle ends without STOP (truncated?)".into())
}

fn memo_op(
    put: bool,
    key: u64,
    stack: &mut Vec<usize>,
    memo: &mut HashMap<u64, usize>,
    pos: usize,
) -> Result<(), String> {
    if put {
        let top = *stack.last().ok_or("PUT on an empty stack")?;
        memo.insert(key, top);
    } else {
        let v = *memo
            .get(&key)
            .ok_or_else(|| format!("GET at byte {pos} of memo {key}, never stored"))?;
        stack.push(v);
    }
    Ok(())
}

fn build(arena: &[Node], at: usize, depth: usize) -> Result<Value, String> {
    if depth > MAX_DEPTH {
        return Err(format!(
            "nested deeper than {MAX_DEPTH} (or a list holds itself)"
        ));
    }
    Ok(match &arena[at] {
        Node::Leaf(v) => v.clone(),
        Node::List(items) => Value::List(
            items
                .iter()
                .map(|&i| build(arena, i, depth + 1))
                .collect::<Result<_, _>>()?,
        ),
        Node::Dict(pairs) => Value::Dict(
            pairs
                .iter()
                .map(|&(k, v)| Ok((build(arena, k, depth + 1)?, build(arena, v, depth + 1)?)))
                .collect::<Result<_, String>>()?,
        ),
    })
}

/// Python's `raw-unicode-escape`: bytes are Latin-1 except `\uXXXX` and `\UXXXXXXXX`.
fn raw_unicode_escape(b: &[u8]) -> Result<String, String> {
    let mut out = String::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        let width = match (b[i], b.get(i + 1)) {
            (b'\\', Some(b'u')) => 4,
            (b'\\', Some(b'U')) => 8,
            _ => 0,
        };
        if width > 0 && i + 2 + width <= b.len() {
            let hex =
                std::str::from_utf8(&b[i + 2..i + 2 + width]).map_err(|_| "bad \\u escape")?;
            let c = u32::from_str_radix(hex, 16)
                .ok()
                .and_then(char::from_u32)
                .ok_or("bad \\u escape")?;
            out.push(c);
            i += 2 + width;
        } else {
            out.push(b[i] as char);
            i += 1;
        }
    }
    Ok(out)
}

/// A protocol-0 STRING argument: a Python literal in single or double quotes with
/// backslash escapes.
fn quoted(b: &[u8]) -> Result<String, String> {
    let q = *b.first().ok_or("empty STRING")?;
    if !(q == b'\'' || q == b'"') || b.len() < 2 || b[b.len() - 1] != q {
        return Err("STRING argument is not quoted".into());
    }
    let inner = &b[1..b.len() - 1];
    let mut out = String::new();
    let mut i = 0;
    while i < inner.len() {
        if inner[i] == b'\\' && i + 1 < inner.len() {
            let (c, used) = match inner[i + 1] {
                b'n' => ('\n', 2),
                b't' => ('\t', 2),
                b'\\' => ('\\', 2),
                b'\'' => ('\'', 2),
                b'"' => ('"', 2),
                b'x' if i + 3 < inner.len() => {
                    let hex =
                        std::str::from_utf8(&inner[i + 2..i + 4]).map_err(|_| "bad \\x escape")?;
                    (
                        u8::from_str_radix(hex, 16).map_err(|_| "bad \\x escape")? as char,
                        4,
                    )
                }
                other => (other as char, 2),
            };
            out.push(c);
            i += used;
        } else {
            out.push(inner[i] as char);
            i += 1;
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(x: &str) -> Value {
        Value::Str(x.into())
    }

    #[test]
    fn pandas_column_labels_decode() {
        // `pickle.dumps([(1, [("sc", "snout", "x"), ("sc", "snout", "y")])], protocol=0)` as
        // pandas writes it, with memo PUTs and a GET of the repeated strings.
        let p =
            b"(lp0\n(L1L\n(lp1\n(Vsc\np2\nVsnout\np3\nVx\np4\ntp5\na(g2\ng3\nVy\np6\ntp7\natp8\na.";
        let v = decode(p).unwrap();
        let cols = Value::List(vec![
            Value::List(vec![s("sc"), s("snout"), s("x")]),
            Value::List(vec![s("sc"), s("snout"), s("y")]),
        ]);
        assert_eq!(v, Value::List(vec![Value::List(vec![Value::Int(1), cols])]));
    }

    #[test]
    fn a_list_stored_then_appended_is_one_list() {
        // PUT the empty list, append to it, then GET it: Python sees the appended list.
        assert!(decode(b"(lp0\ng0\na.")
            .unwrap_err()
            .contains("holds itself"));
        let v = decode(b"(lp0\nI7\na(g0\nt.").unwrap();
        assert_eq!(v, Value::List(vec![Value::List(vec![Value::Int(7)])]));
    }

    #[test]
    fn code_opcodes_are_refused_by_name() {
        let e = decode(b"cos\nsystem\n(S'echo hi'\ntR.").unwrap_err();
        assert!(e.contains("GLOBAL"), "{e}");
        let e = decode(b"(I1\ntR.").unwrap_err();
        assert!(e.contains("REDUCE"), "{e}");
        assert!(decode(b"\x80\x04K\x01.").unwrap_err().contains("0x80"));
    }

    #[test]
    fn malformed_pickles_are_errors() {
        for p in [
            &b""[..],
            b"(l",
            b"a.",
            b"g9\n.",
            b"I12x\n.",
            b"(lp0\nag0\na(lp1\n.",
            b"S'unterminated\n.",
        ] {
            assert!(decode(p).is_err(), "{:?}", String::from_utf8_lossy(p));
        }
        assert_eq!(decode(b"Vcaf\\u00e9\n.").unwrap(), s("café"));
        assert_eq!(decode(b"S'a\\'b'\n.").unwrap(), s("a'b"));
    }
}
