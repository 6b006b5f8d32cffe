//! The module graph of `cableride` and `cableride-cli` has no cycles ("library-first
//! redesign": no module imports another that imports it back).
//!
//! # Edge rule
//!
//! Each source file under `crates/cableride/src` and `crates/cableride-cli/src` is a module:
//! `lib.rs`/`main.rs` are the crate root, `foo/mod.rs` is `foo`, `foo/bar.rs` is `foo::bar`.
//! Comments and string literals are removed first, and so are test modules: files declared
//! `#[cfg(test)] mod x;` (such as `foo/tests.rs`), any module named `tests`, and inline
//! `#[cfg(test)] mod x { … }` blocks.
//!
//! A reference is every path of a `use` statement (its brace tree expanded) that starts with
//! `crate`, `super`, `self` or a child module of the file's module, and every `crate::…`,
//! `super::…` or `self::…` path in the code. `super` resolves relative to the file's module.
//! The path is then resolved through the module tree: a segment naming a child module
//! descends; a segment naming a `pub use` re-export of the current module (for example
//! `crate::path`, the root's `pub use robot::path`) is replaced by the re-export's target;
//! any other segment is an item, and the reference stops at the module holding it.
//!
//! A reference from module `M` to module `T` gives an edge between *siblings*: with `P` the
//! longest common prefix of `M` and `T`, the edge goes from the child of `P` containing `M`
//! to the child of `P` containing `T` (so `robot::path → cable::statics::catenary` is the edge
//! `robot → cable`). References from a module to its own ancestors or descendants give no
//! edge. A cycle is a strongly connected component of more than one module; the test fails
//! listing all of them.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

/// Module path, segments from the crate root (empty = the root).
type ModPath = Vec<String>;

/// Directed graph: node → successors.
type Graph = BTreeMap<String, BTreeSet<String>>;

/// Known cycles, each with the reason it is tolerated (sorted module names, exactly as
/// reported). A listed cycle that no longer occurs fails the test, so the list cannot go stale.
// None today: the last one, cable <-> reference, went when the conductors built from the
// reference numbers moved to cable::conductor (reference now holds plain numbers only).
const ALLOWED_CYCLES: &[(&[&str], &str)] = &[];

/// One parsed source file.
struct Module {
    path: ModPath,
    /// Code with comments, strings and inline test modules removed.
    code: String,
}

/// Removes comments, string and char literals (keeping lifetimes) from Rust source.
fn strip_comments_and_strings(src: &str) -> String {
    let c: Vec<char> = src.chars().collect();
    let mut out = String::with_capacity(src.len());
    let mut i = 0;
    while i < c.len() {
        if c[i] == '/' && c.get(i + 1) == Some(&'/') {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if c[i] == '/' && c.get(i + 1) == Some(&'*') {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
            out.push(' ');
        } else if c[i] == 'r'
            && (c.get(i + 1) == Some(&'"') || c.get(i + 1) == Some(&'#'))
            && (i == 0 || !is_ident(c[i - 1]))
        {
            // Raw string r#"…"#.
            let mut j = i + 1;
            let mut hashes = 0;
            while c.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if c.get(j) == Some(&'"') {
                j += 1;
                loop {
                    if j >= c.len() {
                        break;
                    }
                    if c[j] == '"' && (1..=hashes).all(|k| c.get(j + k) == Some(&'#')) {
                        j += 1 + hashes;
                        break;
                    }
                    j += 1;
                }
                out.push_str("\"\"");
                i = j;
            } else {
                out.push(c[i]);
                i += 1;
            }
        } else if c[i] == '"' {
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    i += 1;
                }
                i += 1;
            }
            i += 1;
            out.push_str("\"\"");
        } else if c[i] == '\'' {
            if c.get(i + 1) == Some(&'\\') {
                let mut j = i + 2;
                while j < c.len() && c[j] != '\'' {
                    j += 1;
                }
                i = j + 1;
                out.push_str("' '");
            } else if c.get(i + 2) == Some(&'\'') {
                i += 3;
                out.push_str("' '");
            } else {
                out.push('\'');
                i += 1;
            }
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

fn is_ident(ch: char) -> bool {
    ch.is_alphanumeric() || ch == '_'
}

/// Index just past the brace matching the `{` at `open`.
fn matching_brace(code: &[char], open: usize) -> usize {
    let mut depth = 0;
    for (k, &ch) in code.iter().enumerate().skip(open) {
        match ch {
            '{' => depth += 1,
            '}' => {
                depth -= 1;
                if depth == 0 {
                    return k + 1;
                }
            }
            _ => {}
        }
    }
    code.len()
}

/// Removes inline `#[cfg(test)] mod x { … }` blocks; returns the code and the names of
/// out-of-line `#[cfg(test)] mod x;` declarations.
fn strip_test_modules(code: &str) -> (String, Vec<String>) {
    let c: Vec<char> = code.chars().collect();
    let marker: Vec<char> = "#[cfg(test)]".chars().collect();
    let mut out = String::new();
    let mut test_files = Vec::new();
    let mut i = 0;
    while i < c.len() {
        if c[i..].starts_with(&marker) {
            // Skip whitespace and further attributes, then look for `mod name`.
            let mut j = i + marker.len();
            loop {
                while j < c.len() && c[j].is_whitespace() {
                    j += 1;
                }
                if c.get(j) == Some(&'#') {
                    while j < c.len() && c[j] != ']' {
                        j += 1;
                    }
                    j += 1;
                } else {
                    break;
                }
            }
            let rest: String = c[j..c.len().min(j + 200)].iter().collect();
            if let Some(after) = rest.strip_prefix("mod ") {
                let name: String = after.chars().take_while(|&ch| is_ident(ch)).collect();
                let k = j + 4 + name.chars().count();
                let mut m = k;
                while m < c.len() && c[m].is_whitespace() {
                    m += 1;
                }
                if c.get(m) == Some(&'{') {
                    i = matching_brace(&c, m);
                    continue;
                } else if c.get(m) == Some(&';') {
                    test_files.push(name);
                    i = m + 1;
                    continue;
                }
            }
        }
        out.push(c[i]);
        i += 1;
    }
    (out, test_files)
}

/// Module path of a source file relative to `src`.
fn module_path(rel: &Path) -> ModPath {
    let mut segs: Vec<String> = rel
        .iter()
        .map(|s| s.to_string_lossy().into_owned())
        .collect();
    let file = segs.pop().expect("a file name");
    let stem = file.trim_end_matches(".rs");
    if !(stem == "mod" || (segs.is_empty() && (stem == "lib" || stem == "main"))) {
        segs.push(stem.to_string());
    }
    segs
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).expect("readable source directory") {
        let p = entry.expect("directory entry").path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// Reads the non-test modules of the crate whose sources are in `src`.
fn read_crate(src: &Path) -> Vec<Module> {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    files.sort();
    let mut modules = Vec::new();
    let mut test_modules: BTreeSet<ModPath> = BTreeSet::new();
    for f in &files {
        let text = fs::read_to_string(f).expect("readable source file");
        let (code, tests) = strip_test_modules(&strip_comments_and_strings(&text));
        let path = module_path(f.strip_prefix(src).expect("file under src"));
        for t in tests {
            let mut p = path.clone();
            p.push(t);
            test_modules.insert(p);
        }
        modules.push(Module { path, code });
    }
    modules
        .retain(|m| !test_modules.contains(&m.path) && m.path.last().is_none_or(|s| s != "tests"));
    modules
}

/// Expands the use tree `tree` (text after `use`, without the `;`) into full paths.
fn expand_use_tree(tree: &str) -> Vec<Vec<String>> {
    fn parse(chars: &[char], i: &mut usize, prefix: &[String], out: &mut Vec<Vec<String>>) {
        let mut path: Vec<String> = prefix.to_vec();
        loop {
            while *i < chars.len() && chars[*i].is_whitespace() {
                *i += 1;
            }
            if *i >= chars.len() {
                break;
            }
            if chars[*i] == '{' {
                *i += 1;
                loop {
                    parse(chars, i, &path, out);
                    while *i < chars.len() && chars[*i].is_whitespace() {
                        *i += 1;
                    }
                    match chars.get(*i) {
                        Some(',') => *i += 1,
                        Some('}') => {
                            *i += 1;
                            return;
                        }
                        _ => return,
                    }
                    while *i < chars.len() && chars[*i].is_whitespace() {
                        *i += 1;
                    }
                    if chars.get(*i) == Some(&'}') {
                        *i += 1;
                        return;
                    }
                }
            }
            let start = *i;
            while *i < chars.len() && (is_ident(chars[*i]) || chars[*i] == '*') {
                *i += 1;
            }
            let seg: String = chars[start..*i].iter().collect();
            if seg.is_empty() {
                break;
            }
            if seg == "self" && !path.is_empty() && path.len() == prefix.len() {
                // `a::{self, …}` names `a` itself.
            } else if seg != "*" && seg != "as" {
                path.push(seg);
            }
            while *i < chars.len() && chars[*i].is_whitespace() {
                *i += 1;
            }
            if chars[*i..].starts_with(&[':', ':']) {
                *i += 2;
                continue;
            }
            // Optional `as name`.
            let rest: String = chars[*i..].iter().take(3).collect();
            if rest.starts_with("as") && rest.chars().nth(2).is_some_and(char::is_whitespace) {
                *i += 2;
                while *i < chars.len() && chars[*i].is_whitespace() {
                    *i += 1;
                }
                while *i < chars.len() && is_ident(chars[*i]) {
                    *i += 1;
                }
            }
            break;
        }
        if path.len() > prefix.len() || (!path.is_empty() && path.len() == prefix.len()) {
            out.push(path);
        }
    }
    let chars: Vec<char> = tree.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    parse(&chars, &mut i, &[], &mut out);
    out
}

/// `use` statements of `code`: (is `pub`, expanded paths), and the code without them.
fn use_statements(code: &str) -> (Vec<(bool, Vec<String>)>, String) {
    let c: Vec<char> = code.chars().collect();
    let mut uses = Vec::new();
    let mut rest = String::new();
    let mut i = 0;
    while i < c.len() {
        let boundary = i == 0 || !is_ident(c[i - 1]);
        if boundary && c[i..].starts_with(&['u', 's', 'e']) && c.get(i + 3) == Some(&' ') {
            let end = (i..c.len()).find(|&k| c[k] == ';').unwrap_or(c.len());
            let tree: String = c[i + 4..end].iter().collect();
            let before: String = rest
                .chars()
                .rev()
                .take(20)
                .collect::<Vec<_>>()
                .into_iter()
                .rev()
                .collect();
            let is_pub = before.trim_end().ends_with("pub") || before.trim_end().ends_with(')');
            for p in expand_use_tree(&tree) {
                uses.push((is_pub, p));
            }
            i = end + 1;
            continue;
        }
        rest.push(c[i]);
        i += 1;
    }
    (uses, rest)
}

/// `crate::…`, `super::…` and `self::…` paths in code (outside `use` statements).
fn code_paths(code: &str) -> Vec<Vec<String>> {
    let c: Vec<char> = code.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < c.len() {
        let boundary = i == 0 || !(is_ident(c[i - 1]) || c[i - 1] == ':');
        if boundary && is_ident(c[i]) {
            let start = i;
            while i < c.len() && is_ident(c[i]) {
                i += 1;
            }
            let first: String = c[start..i].iter().collect();
            if !matches!(first.as_str(), "crate" | "super" | "self") {
                continue;
            }
            let mut path = vec![first];
            while c[i..].starts_with(&[':', ':']) && c.get(i + 2).is_some_and(|&ch| is_ident(ch)) {
                i += 2;
                let s = i;
                while i < c.len() && is_ident(c[i]) {
                    i += 1;
                }
                path.push(c[s..i].iter().collect());
            }
            if path.len() > 1 {
                out.push(path);
            }
        } else {
            i += 1;
        }
    }
    out
}

/// The crate's modules, re-exports and references, resolved into sibling edges.
struct CrateGraph {
    modules: BTreeSet<ModPath>,
    /// Per module: re-exported name → absolute target path (not yet resolved).
    reexports: BTreeMap<ModPath, BTreeMap<String, Vec<String>>>,
    /// Per module: absolute reference paths (not yet resolved).
    references: BTreeMap<ModPath, Vec<Vec<String>>>,
}

/// Makes `path` (as written in module `m`) absolute, or `None` for an external path.
fn absolute(m: &ModPath, path: &[String], modules: &BTreeSet<ModPath>) -> Option<Vec<String>> {
    let mut base: Vec<String> = m.clone();
    let mut segs = path;
    match segs.first().map(String::as_str) {
        Some("crate") => {
            base.clear();
            segs = &segs[1..];
        }
        Some("self") => segs = &segs[1..],
        Some("super") => {
            while segs.first().map(String::as_str) == Some("super") {
                base.pop();
                segs = &segs[1..];
            }
        }
        Some(first) => {
            let mut child = m.clone();
            child.push(first.to_string());
            if !modules.contains(&child) {
                return None;
            }
        }
        None => return None,
    }
    base.extend(segs.iter().cloned());
    Some(base)
}

impl CrateGraph {
    fn new(parsed: &[Module]) -> Self {
        let modules: BTreeSet<ModPath> = parsed.iter().map(|m| m.path.clone()).collect();
        let mut reexports = BTreeMap::new();
        let mut references = BTreeMap::new();
        for m in parsed {
            let (uses, rest) = use_statements(&m.code);
            let mut re: BTreeMap<String, Vec<String>> = BTreeMap::new();
            let mut refs = Vec::new();
            for (is_pub, p) in uses {
                if let Some(abs) = absolute(&m.path, &p, &modules) {
                    if is_pub {
                        re.insert(p.last().expect("non-empty path").clone(), abs.clone());
                    }
                    refs.push(abs);
                }
            }
            for p in code_paths(&rest) {
                if let Some(abs) = absolute(&m.path, &p, &modules) {
                    refs.push(abs);
                }
            }
            reexports.insert(m.path.clone(), re);
            references.insert(m.path.clone(), refs);
        }
        Self {
            modules,
            reexports,
            references,
        }
    }

    /// The module an absolute path refers to (itself or the module holding the item).
    fn resolve(&self, path: &[String], depth: usize) -> ModPath {
        let mut cur: ModPath = Vec::new();
        for (k, seg) in path.iter().enumerate() {
            let mut child = cur.clone();
            child.push(seg.clone());
            if self.modules.contains(&child) {
                cur = child;
            } else if let Some(target) = self.reexports.get(&cur).and_then(|r| r.get(seg))
                && depth < 8
                && target.as_slice() != &path[..=k]
            {
                let mut t = target.clone();
                t.extend(path[k + 1..].iter().cloned());
                return self.resolve(&t, depth + 1);
            } else {
                break;
            }
        }
        cur
    }

    /// Sibling edges, named `prefix::a::b`.
    fn edges(&self, prefix: &str) -> Graph {
        let name = |p: &[String]| {
            std::iter::once(prefix.to_string())
                .chain(p.iter().cloned())
                .collect::<Vec<_>>()
                .join("::")
        };
        let mut g: Graph = self
            .modules
            .iter()
            .map(|m| (name(m), BTreeSet::new()))
            .collect();
        for (m, refs) in &self.references {
            for r in refs {
                let t = self.resolve(r, 0);
                let p = m.iter().zip(&t).take_while(|(a, b)| a == b).count();
                if p == m.len() || p == t.len() {
                    continue; // ancestor or descendant
                }
                g.entry(name(&m[..=p])).or_default().insert(name(&t[..=p]));
            }
        }
        g
    }
}

/// Strongly connected components with more than one node (Tarjan), each sorted.
fn cycles(g: &Graph) -> Vec<Vec<String>> {
    struct State<'a> {
        g: &'a Graph,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        on_stack: BTreeSet<&'a str>,
        stack: Vec<&'a str>,
        next: usize,
        out: Vec<Vec<String>>,
    }
    fn visit<'a>(s: &mut State<'a>, v: &'a str) {
        s.index.insert(v, s.next);
        s.low.insert(v, s.next);
        s.next += 1;
        s.stack.push(v);
        s.on_stack.insert(v);
        if let Some(succ) = s.g.get(v) {
            for w in succ {
                let w = w.as_str();
                if !s.index.contains_key(w) {
                    visit(s, w);
                    let lw = s.low[w];
                    let lv = s.low.get_mut(v).expect("visited");
                    *lv = (*lv).min(lw);
                } else if s.on_stack.contains(w) {
                    let iw = s.index[w];
                    let lv = s.low.get_mut(v).expect("visited");
                    *lv = (*lv).min(iw);
                }
            }
        }
        if s.low[v] == s.index[v] {
            let mut comp = Vec::new();
            loop {
                let w = s.stack.pop().expect("non-empty stack");
                s.on_stack.remove(w);
                comp.push(w.to_string());
                if w == v {
                    break;
                }
            }
            if comp.len() > 1 {
                comp.sort();
                s.out.push(comp);
            }
        }
    }
    let mut s = State {
        g,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        on_stack: BTreeSet::new(),
        stack: Vec::new(),
        next: 0,
        out: Vec::new(),
    };
    for v in g.keys() {
        if !s.index.contains_key(v.as_str()) {
            visit(&mut s, v);
        }
    }
    s.out.sort();
    s.out
}

fn graph(edges: &[(&str, &str)]) -> Graph {
    let mut g = Graph::new();
    for &(a, b) in edges {
        g.entry(a.to_string()).or_default().insert(b.to_string());
        g.entry(b.to_string()).or_default();
    }
    g
}

#[test]
fn cycle_finder_reports_a_cycle_and_only_a_cycle() {
    let with = graph(&[("a", "b"), ("b", "c"), ("c", "a"), ("c", "d"), ("e", "d")]);
    assert_eq!(cycles(&with), vec![vec!["a", "b", "c"]]);
    let two = graph(&[("x", "y"), ("y", "x"), ("p", "q"), ("q", "p"), ("x", "p")]);
    assert_eq!(cycles(&two), vec![vec!["p", "q"], vec!["x", "y"]]);
    let without = graph(&[("a", "b"), ("b", "c"), ("a", "c"), ("d", "a")]);
    assert!(cycles(&without).is_empty());
}

#[test]
fn use_trees_and_reexports_resolve() {
    assert_eq!(
        expand_use_tree("crate::cable::{self, catenary::Catenary, X as Y}"),
        vec![
            vec!["crate", "cable"],
            vec!["crate", "cable", "catenary", "Catenary"],
            vec!["crate", "cable", "X"],
        ]
    );
    let src = [
        Module {
            path: vec![],
            code: "pub use robot::path;".into(),
        },
        Module {
            path: vec!["robot".into()],
            code: String::new(),
        },
        Module {
            path: vec!["robot".into(), "path".into()],
            code: "fn f() -> super::super::cable::C { todo!() }".into(),
        },
        Module {
            path: vec!["cable".into()],
            code: String::new(),
        },
        Module {
            path: vec!["cable".into(), "cat".into()],
            code: "use crate::path::PathPoint;".into(),
        },
    ];
    let g = CrateGraph::new(&src).edges("k");
    assert_eq!(cycles(&g), vec![vec!["k::cable", "k::robot"]]);
    assert!(g["k::cable"].contains("k::robot"));
    assert!(g["k::robot"].contains("k::cable"));
}

#[test]
fn module_graph_has_no_cycles() {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    let crates = [
        ("cableride", here.join("src")),
        ("cableride_cli", here.join("../cableride-cli/src")),
    ];
    let mut all = Graph::new();
    let mut n_modules = BTreeMap::new();
    for (name, src) in &crates {
        let parsed = read_crate(src);
        n_modules.insert(*name, parsed.len());
        all.extend(CrateGraph::new(&parsed).edges(name));
    }
    let n_edges: usize = all.values().map(BTreeSet::len).sum();
    println!("modules per crate: {n_modules:?}; sibling edges: {n_edges}");
    for (a, succ) in &all {
        for b in succ {
            println!("  {a} -> {b}");
        }
    }
    // The walker must have read the sources: both crates have many modules and the robot
    // rides the cable.
    assert!(n_modules["cableride"] >= 40, "{n_modules:?}");
    assert!(n_modules["cableride_cli"] >= 15, "{n_modules:?}");
    assert!(n_edges >= 30, "{n_edges} edges");
    assert!(all["cableride::robot"].contains("cableride::cable"));

    let allowed: Vec<Vec<String>> = ALLOWED_CYCLES
        .iter()
        .map(|(c, _)| c.iter().map(ToString::to_string).collect())
        .collect();
    let all_cycles = cycles(&all);
    let found: Vec<Vec<String>> = all_cycles
        .iter()
        .filter(|c| !allowed.contains(c))
        .cloned()
        .collect();
    assert!(
        found.is_empty(),
        "module cycles (strongly connected components):\n{}",
        found
            .iter()
            .map(|c| format!("  {}", c.join(" <-> ")))
            .collect::<Vec<_>>()
            .join("\n")
    );
    for c in &allowed {
        assert!(
            all_cycles.contains(c),
            "allow-listed cycle {c:?} no longer occurs: remove it from ALLOWED_CYCLES"
        );
    }
}
