//! The layout of crate/src: layers that only look down, no import cycles between core files,
//! and the README's module tree equal to the files on disk.
//!
//! Every `crate::`/`super::` path of every file (use trees and inline paths, comments stripped;
//! test modules count, since they are compiled into the file) is resolved to the file that
//! defines it, through the `pub use` re-exports of the folders' `mod.rs` and of `lib.rs`. A
//! folder's index declaring and re-exporting its own children is not a dependency of it.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::Path;

/// Layers, bottom to top: a file may use its own layer and the ones below.
const LAYERS: [(&str, u8); 10] = [
    ("error.rs", 0),
    ("se2.rs", 0),
    ("shape", 1),
    ("kinematics", 2),
    ("physics", 3),
    ("geometry", 4),
    ("analysis", 5),
    ("figure", 6),
    ("bindings", 7),
    ("lib.rs", 8),
];

/// The files checked for cycles: the core (the bindings have their own plan).
fn in_core(file: &str) -> bool {
    !file.starts_with("bindings/")
}

fn layer(file: &str) -> Option<u8> {
    let top = file.split('/').next()?;
    LAYERS.iter().find(|(t, _)| *t == top).map(|&(_, l)| l)
}

/// Source text with comments and the contents of string literals blanked (so that `"//"` is
/// not a comment, `'"'` does not open a string, and a path in a string is no import).
fn strip_comments(text: &str) -> String {
    let b: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        let next = b.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < b.len() && b[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < b.len() {
                if b[i] == '/' && b.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if b[i] == '*' && b.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    if b[i] == '\n' {
                        out.push('\n');
                    }
                    i += 1;
                }
            }
        } else if c == 'r' && (next == Some('"') || next == Some('#')) && !prev_is_ident(&b, i) {
            let mut j = i + 1;
            let mut hashes = 0;
            while b.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if b.get(j) != Some(&'"') {
                out.push(c);
                i += 1;
                continue;
            }
            j += 1;
            while j < b.len()
                && !(b[j] == '"' && (0..hashes).all(|k| b.get(j + 1 + k) == Some(&'#')))
            {
                j += 1;
            }
            let end = (j + 1 + hashes).min(b.len());
            out.extend(b[i..end].iter().map(|&ch| blank(ch)));
            i = end;
        } else if c == '"' {
            let mut j = i + 1;
            while j < b.len() && b[j] != '"' {
                j += if b[j] == '\\' { 2 } else { 1 };
            }
            let end = (j + 1).min(b.len());
            out.extend(b[i..end].iter().map(|&ch| blank(ch)));
            i = end;
        } else if c == '\'' {
            // A char literal ('x', '\n', '\u{..}') or a lifetime ('a).
            let end = if next == Some('\\') {
                (i + 2..b.len()).find(|&j| b[j] == '\'').map(|j| j + 1)
            } else if b.get(i + 2) == Some(&'\'') {
                Some(i + 3)
            } else {
                None
            };
            let end = end.unwrap_or(i + 1);
            out.extend(&b[i..end]);
            i = end;
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

/// A character of a string literal as the path scan sees it: line breaks kept, the rest blank.
fn blank(c: char) -> char {
    if c == '\n' {
        '\n'
    } else {
        ' '
    }
}

fn prev_is_ident(b: &[char], i: usize) -> bool {
    i > 0 && (b[i - 1].is_alphanumeric() || b[i - 1] == '_')
}

/// `a::b::{c, d::{e, f as g}, self}` → `a::b::c`, `a::b::d::e`, `a::b::d::f`, `a::b`.
fn expand(tree: &str) -> Vec<String> {
    let tree: String = tree.split_whitespace().collect::<Vec<_>>().join(" ");
    let Some(open) = tree.find('{') else {
        return vec![tree.split(" as ").next().unwrap_or("").trim().to_string()];
    };
    let prefix = &tree[..open];
    let inner = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
    let mut parts = Vec::new();
    let (mut depth, mut cur) = (0, String::new());
    for ch in inner.chars() {
        match ch {
            '{' => depth += 1,
            '}' => depth -= 1,
            _ => {}
        }
        if ch == ',' && depth == 0 {
            parts.push(std::mem::take(&mut cur));
        } else {
            cur.push(ch);
        }
    }
    parts.push(cur);
    let mut out = Vec::new();
    for part in parts.iter().map(|p| p.trim()).filter(|p| !p.is_empty()) {
        for p in expand(part) {
            if p == "self" {
                out.push(prefix.trim_end_matches(':').to_string());
            } else {
                out.push(format!("{prefix}{p}"));
            }
        }
    }
    out
}

/// The module path of a file: `physics/rft/mod.rs` → [physics, rft].
fn module_of(file: &str) -> Vec<String> {
    let mut parts: Vec<String> = file
        .trim_end_matches(".rs")
        .split('/')
        .map(String::from)
        .collect();
    if matches!(parts.last().map(String::as_str), Some("mod") | Some("lib")) {
        parts.pop();
    }
    parts
}

/// How many inline `mod name {` blocks enclose byte `pos` (for `super::` inside `mod tests`).
fn inline_depth(code: &str, pos: usize) -> usize {
    let bytes = code.as_bytes();
    let mut depth = 0;
    let mut from = 0;
    while let Some(k) = code[from..].find("mod ") {
        let start = from + k;
        from = start + 4;
        if start > pos {
            break;
        }
        if start > 0 && (bytes[start - 1].is_ascii_alphanumeric() || bytes[start - 1] == b'_') {
            continue;
        }
        let rest = &code[start + 4..];
        let name_len = rest
            .find(|c: char| !(c.is_alphanumeric() || c == '_'))
            .unwrap_or(rest.len());
        let after = rest[name_len..].trim_start();
        if name_len == 0 || !after.starts_with('{') {
            continue;
        }
        let open = start + 4 + name_len + (rest[name_len..].len() - after.len());
        let mut level = 0;
        let mut end = bytes.len();
        for (j, &ch) in bytes.iter().enumerate().skip(open) {
            match ch {
                b'{' => level += 1,
                b'}' => {
                    level -= 1;
                    if level == 0 {
                        end = j;
                        break;
                    }
                }
                _ => {}
            }
        }
        if pos > open && pos < end {
            depth += 1;
        }
    }
    depth
}

/// Every `crate::`, `super::` or `self::` path of a file, absolute (segments after `crate`).
fn paths(file: &str, code: &str) -> Vec<Vec<String>> {
    let mut raw: Vec<(String, usize)> = Vec::new();
    let bytes = code.as_bytes();
    let is_ident = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    let mut blanked = code.to_string();
    let mut from = 0;
    while let Some(k) = code[from..].find("use ") {
        let start = from + k;
        from = start + 4;
        if start > 0 && (is_ident(bytes[start - 1]) || bytes[start - 1] == b':') {
            continue;
        }
        let tree = code[start + 4..].trim_start();
        if !(tree.starts_with("crate::")
            || tree.starts_with("super::")
            || tree.starts_with("self::"))
        {
            continue;
        }
        let Some(semi) = code[start..].find(';') else {
            continue;
        };
        let end = start + semi;
        let body = &code[start + 4..end];
        for p in expand(body.trim()) {
            raw.push((p, inline_depth(code, start)));
        }
        blanked.replace_range(start..end, &" ".repeat(end - start));
        from = end;
    }
    let bb = blanked.as_bytes();
    for root in ["crate::", "super::"] {
        let mut from = 0;
        while let Some(k) = blanked[from..].find(root) {
            let start = from + k;
            from = start + root.len();
            if start > 0 && (is_ident(bb[start - 1]) || bb[start - 1] == b':') {
                continue;
            }
            let mut end = start;
            while end < bb.len() && (is_ident(bb[end]) || bb[end] == b':') {
                end += 1;
            }
            raw.push((
                blanked[start..end].trim_end_matches(':').to_string(),
                inline_depth(code, start),
            ));
        }
    }
    let base = module_of(file);
    raw.into_iter()
        .map(|(p, depth)| {
            let segs: Vec<&str> = p.split("::").collect();
            if segs[0] == "crate" {
                return segs[1..].iter().map(|s| s.to_string()).collect();
            }
            // `super` inside an inline `mod tests` is the file itself.
            let mut cur: Vec<String> = base.clone();
            cur.extend(std::iter::repeat_n(String::from("<inline>"), depth));
            let mut rest = &segs[..];
            while let Some((&s, tail)) = rest.split_first() {
                match s {
                    "super" => {
                        cur.pop();
                    }
                    "self" => {}
                    _ => break,
                }
                rest = tail;
            }
            cur.extend(rest.iter().map(|s| s.to_string()));
            cur.retain(|s| s != "<inline>");
            cur
        })
        .collect()
}

struct Crate {
    files: BTreeMap<String, String>,
    modules: BTreeMap<Vec<String>, String>,
    reexports: BTreeMap<(Vec<String>, String), Vec<String>>,
}

impl Crate {
    fn read(src: &Path) -> Crate {
        let mut files = BTreeMap::new();
        let mut stack = vec![src.to_path_buf()];
        while let Some(dir) = stack.pop() {
            for entry in fs::read_dir(&dir).unwrap() {
                let path = entry.unwrap().path();
                if path.is_dir() {
                    stack.push(path);
                } else if path.extension().is_some_and(|e| e == "rs") {
                    let rel = path
                        .strip_prefix(src)
                        .unwrap()
                        .to_string_lossy()
                        .replace('\\', "/");
                    files.insert(rel, strip_comments(&fs::read_to_string(&path).unwrap()));
                }
            }
        }
        Crate::new(files)
    }

    fn new(files: BTreeMap<String, String>) -> Crate {
        let modules = files.keys().map(|f| (module_of(f), f.clone())).collect();
        let mut reexports = BTreeMap::new();
        for (file, code) in &files {
            if !(file.ends_with("mod.rs") || file == "lib.rs") {
                continue;
            }
            let here = module_of(file);
            let mut from = 0;
            while let Some(k) = code[from..].find("pub use ") {
                let start = from + k + 8;
                let Some(semi) = code[start..].find(';') else {
                    break;
                };
                for p in expand(&code[start..start + semi]) {
                    let segs: Vec<String> = p.split("::").map(String::from).collect();
                    let full = match segs[0].as_str() {
                        "crate" => segs[1..].to_vec(),
                        "self" => here.iter().chain(&segs[1..]).cloned().collect(),
                        _ => here.iter().chain(&segs).cloned().collect(),
                    };
                    if let Some(name) = full.last() {
                        reexports.insert((here.clone(), name.clone()), full.clone());
                    }
                }
                from = start + semi;
            }
        }
        Crate {
            files,
            modules,
            reexports,
        }
    }

    /// The file that defines `path`: the longest module prefix, followed through re-exports.
    fn resolve(&self, path: &[String], hops: usize) -> Option<&String> {
        for k in (0..=path.len()).rev() {
            if let Some(file) = self.modules.get(&path[..k]) {
                if k < path.len() && hops < 16 {
                    if let Some(target) = self.reexports.get(&(path[..k].to_vec(), path[k].clone()))
                    {
                        if target[..] != path[..=k] {
                            let mut next = target.clone();
                            next.extend_from_slice(&path[k + 1..]);
                            return self.resolve(&next, hops + 1);
                        }
                    }
                }
                return Some(file);
            }
        }
        None
    }

    /// file → the files it uses (an index's own children left out).
    fn edges(&self) -> BTreeMap<String, BTreeSet<String>> {
        let mut edges: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        for (file, code) in &self.files {
            let entry = edges.entry(file.clone()).or_default();
            let index_dir = (file.ends_with("mod.rs") || file == "lib.rs")
                .then(|| file.rsplit_once('/').map_or("", |(d, _)| d).to_string());
            for p in paths(file, code) {
                let Some(target) = self.resolve(&p, 0) else {
                    continue;
                };
                let own_child = index_dir
                    .as_ref()
                    .is_some_and(|d| d.is_empty() || target.starts_with(&format!("{d}/")));
                if target != file && !own_child {
                    entry.insert(target.clone());
                }
            }
        }
        edges
    }
}

/// Imports of a higher layer, as "file → file" lines.
fn upward(edges: &BTreeMap<String, BTreeSet<String>>) -> Vec<String> {
    let mut out = Vec::new();
    for (a, targets) in edges {
        for b in targets {
            match (layer(a), layer(b)) {
                (Some(la), Some(lb)) if lb > la => out.push(format!("{a} → {b}")),
                (None, _) => out.push(format!("{a}: in no layer")),
                _ => {}
            }
        }
    }
    out
}

/// Groups of core files that reach each other through imports (strongly connected, > 1 file).
fn cycles(edges: &BTreeMap<String, BTreeSet<String>>) -> Vec<Vec<String>> {
    let nodes: Vec<&String> = edges.keys().filter(|f| in_core(f)).collect();
    let reach = |from: &String| -> BTreeSet<String> {
        let mut seen = BTreeSet::new();
        let mut todo = vec![from.clone()];
        while let Some(f) = todo.pop() {
            for t in edges.get(&f).into_iter().flatten().filter(|t| in_core(t)) {
                if seen.insert(t.clone()) {
                    todo.push(t.clone());
                }
            }
        }
        seen
    };
    let reaches: BTreeMap<&String, BTreeSet<String>> =
        nodes.iter().map(|&f| (f, reach(f))).collect();
    let mut groups: Vec<Vec<String>> = Vec::new();
    let mut placed = BTreeSet::new();
    for &a in &nodes {
        if placed.contains(a) || !reaches[a].contains(a) {
            continue;
        }
        let group: Vec<String> = nodes
            .iter()
            .filter(|&&b| reaches[a].contains(b) && reaches[b].contains(a))
            .map(|b| (*b).clone())
            .collect();
        placed.extend(group.iter().cloned());
        groups.push(group);
    }
    groups
}

fn src() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

#[test]
fn no_module_imports_a_higher_layer() {
    let up = upward(&Crate::read(&src()).edges());
    assert!(
        up.is_empty(),
        "imports of a higher layer:\n{}",
        up.join("\n")
    );
}

#[test]
fn no_two_core_files_import_each_other() {
    let found = cycles(&Crate::read(&src()).edges());
    let text: Vec<String> = found.iter().map(|g| g.join(" ↔ ")).collect();
    assert!(found.is_empty(), "import cycles:\n{}", text.join("\n"));
}

/// The checks themselves, on small made-up crates: each violation is found, and the index
/// pattern (a mod.rs re-exporting its children, a test module's `use super::*`) is not one.
#[test]
fn the_checks_find_what_they_look_for() {
    let krate = |files: &[(&str, &str)]| {
        Crate::new(
            files
                .iter()
                .map(|(f, c)| (f.to_string(), strip_comments(c)))
                .collect(),
        )
    };
    let clean = krate(&[
        ("lib.rs", "pub mod shape; pub mod analysis; pub use error::Error;"),
        ("error.rs", "pub struct Error;"),
        ("shape/mod.rs", "pub(crate) mod grid;\npub use grid::Grid;\n"),
        ("shape/grid.rs", "use crate::Error; // crate::analysis::predict\npub struct Grid;\n#[cfg(test)]\nmod tests {\n    use super::*;\n}"),
        ("analysis/mod.rs", "pub(crate) mod predict;\npub use predict::predict;\n"),
        ("analysis/predict.rs", "use crate::shape::{Grid};\nfn f() { let s = \"crate::analysis\"; }"),
    ]);
    let e = clean.edges();
    assert!(upward(&e).is_empty(), "{:?}", upward(&e));
    assert!(cycles(&e).is_empty(), "{:?}", cycles(&e));
    assert_eq!(
        e["analysis/predict.rs"],
        BTreeSet::from(["shape/grid.rs".to_string()])
    );
    assert_eq!(e["shape/grid.rs"], BTreeSet::from(["error.rs".to_string()]));

    // An inline path to a higher layer, resolved through the facade.
    let up = krate(&[
        ("lib.rs", "pub mod shape; pub mod analysis;"),
        (
            "shape/mod.rs",
            "pub(crate) mod grid;\npub use grid::Grid;\n",
        ),
        (
            "shape/grid.rs",
            "pub struct Grid;\nfn f() { crate::analysis::predict(); }",
        ),
        (
            "analysis/mod.rs",
            "pub(crate) mod predict;\npub use predict::predict;\n",
        ),
        ("analysis/predict.rs", "pub fn predict() {}"),
    ]);
    assert_eq!(
        upward(&up.edges()),
        vec!["shape/grid.rs → analysis/predict.rs".to_string()]
    );

    // Two files of one layer through a third, in a nested use tree.
    let cyc = krate(&[
        ("lib.rs", "pub mod physics;"),
        (
            "physics/mod.rs",
            "pub(crate) mod a;\npub(crate) mod b;\npub(crate) mod c;\n",
        ),
        ("physics/a.rs", "use crate::physics::{b::{B}, c};"),
        ("physics/b.rs", "use crate::physics::c::C;"),
        ("physics/c.rs", "pub struct C;\nfn g() { super::a::f(); }"),
    ]);
    let found = cycles(&cyc.edges());
    assert_eq!(
        found,
        vec![vec!["physics/a.rs", "physics/b.rs", "physics/c.rs"]]
    );
}

/// The README's tree of crate/src (the code block under "The method, module by module"):
/// every file it names, with its folder.
fn readme_tree(readme: &str) -> BTreeSet<String> {
    let mut names = BTreeSet::new();
    let mut inside = false;
    let mut stack: Vec<(usize, String)> = Vec::new();
    for line in readme.lines() {
        if line.trim_end() == "crate/src/" {
            inside = true;
            continue;
        }
        if !inside {
            continue;
        }
        if line.starts_with("```") {
            break;
        }
        let indent = line.len() - line.trim_start().len();
        let Some(name) = line.split_whitespace().next() else {
            continue;
        };
        if !(name.ends_with(".rs") || name.ends_with('/')) {
            continue;
        }
        while stack.last().is_some_and(|(i, _)| *i >= indent) {
            stack.pop();
        }
        let dir: String = stack.iter().map(|(_, d)| d.as_str()).collect();
        if name.ends_with('/') {
            stack.push((indent, name.to_string()));
        } else {
            names.insert(format!("{dir}{name}"));
        }
    }
    names
}

#[test]
fn the_readme_tree_names_every_file_and_only_files_that_exist() {
    let readme =
        fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../README.md")).unwrap();
    let tree = readme_tree(&readme);
    let on_disk: BTreeSet<String> = Crate::read(&src()).files.keys().cloned().collect();
    let missing: Vec<&String> = on_disk.difference(&tree).collect();
    let stale: Vec<&String> = tree.difference(&on_disk).collect();
    assert!(
        missing.is_empty(),
        "files under crate/src the README's tree omits: {missing:?}"
    );
    assert!(
        stale.is_empty(),
        "files in the README's tree that do not exist: {stale:?}"
    );
}

#[test]
fn the_readme_tree_reader_follows_indentation() {
    let text = "x\n```\ncrate/src/\n  lib.rs    the index\n  shape/    layer 1\n    grid.rs  grids\n    deep/\n      a.rs  a\n  se2.rs    group\n```\nshape/not.rs";
    let expect: BTreeSet<String> = ["lib.rs", "shape/grid.rs", "shape/deep/a.rs", "se2.rs"]
        .into_iter()
        .map(String::from)
        .collect();
    assert_eq!(readme_tree(text), expect);
}
