//! The crate's modules form layers: no module uses one that uses it back, directly or through
//! others, and the same holds between sibling modules taken whole (a use from anywhere inside
//! `physics::solve` into anywhere inside `physics::model` counts as `solve → model`). So the
//! physics reads bottom-up (parameters, model, input, solve, output) and main → cli → app →
//! physics, nothing back up.
//!
//! The graph is read from the sources: every `crate::…` and `super::…` path, and every `use` of
//! a child module, resolved to the longest module path it names. (`cargo modules dependencies
//! --acyclic` would do the same from rust-analyzer's view; this needs no tool install.)
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Module path (`physics::solve::spectral`) of a source file under `src/`.
fn module_of(rel: &Path) -> Option<Vec<String>> {
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    let file = parts.pop()?;
    match file.as_str() {
        "lib.rs" if parts.is_empty() => {}
        "main.rs" if parts.is_empty() => return None,
        "mod.rs" => {}
        f => parts.push(f.strip_suffix(".rs")?.to_owned()),
    }
    Some(parts)
}

/// The source without comments, string literals and the trailing `#[cfg(test)] mod tests`.
fn code_of(text: &str) -> String {
    let text = match text.find("#[cfg(test)]\nmod tests") {
        Some(i) => &text[..i],
        None => text,
    };
    let mut out = String::with_capacity(text.len());
    for line in text.lines() {
        let line = match line.find("//") {
            Some(i) => &line[..i],
            None => line,
        };
        // Drop string literals (paths in messages are not uses).
        let mut in_string = false;
        let mut prev = ' ';
        for c in line.chars() {
            if c == '"' && prev != '\\' {
                in_string = !in_string;
            } else if !in_string {
                out.push(c);
            }
            prev = c;
        }
        out.push('\n');
    }
    out
}

/// Every `a::b::c` path starting at `i` in `code` (identifiers and `::`).
fn path_at(code: &str, i: usize) -> Vec<String> {
    let rest = &code[i..];
    let end = rest
        .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
        .unwrap_or(rest.len());
    rest[..end]
        .split("::")
        .filter(|s| !s.is_empty())
        .map(String::from)
        .collect()
}

/// The module a path refers to: the longest prefix that is a module.
fn resolve(path: &[String], modules: &BTreeSet<Vec<String>>) -> Option<Vec<String>> {
    (1..=path.len())
        .rev()
        .map(|n| path[..n].to_vec())
        .find(|p| modules.contains(p))
}

fn uses(module: &[String], code: &str, modules: &BTreeSet<Vec<String>>) -> BTreeSet<Vec<String>> {
    let mut out = BTreeSet::new();
    let bytes = code.as_bytes();
    for (i, _) in code.match_indices("crate::") {
        if i > 0 && (bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_') {
            continue;
        }
        let p = path_at(code, i + "crate::".len());
        if let Some(m) = resolve(&p, modules) {
            out.insert(m);
        }
    }
    for (i, _) in code.match_indices("super::") {
        if i > 0
            && (bytes[i - 1].is_ascii_alphanumeric()
                || bytes[i - 1] == b'_'
                || bytes[i - 1] == b':')
        {
            continue;
        }
        // `super::super::x` climbs twice.
        let mut base = module.to_vec();
        let mut j = i;
        while code[j..].starts_with("super::") {
            base.pop();
            j += "super::".len();
        }
        let mut p = base;
        p.extend(path_at(code, j));
        if let Some(m) = resolve(&p, modules) {
            out.insert(m);
        }
    }
    // `use child::…` and `child::item` paths from a parent module.
    for m in modules {
        if m.len() == module.len() + 1 && m.starts_with(module) {
            let name = format!("{}::", m[m.len() - 1]);
            let used = code.match_indices(&name).any(|(i, _)| {
                i == 0 || {
                    let b = bytes[i - 1];
                    !(b.is_ascii_alphanumeric() || b == b'_' || b == b':')
                }
            });
            if used {
                out.insert(m.clone());
            }
        }
    }
    out.remove(module);
    out
}

fn graph() -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    let mut stack = vec![src.clone()];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|e| e == "rs") {
                files.push(p);
            }
        }
    }
    let mut sources = BTreeMap::new();
    for f in files {
        if let Some(m) = module_of(f.strip_prefix(&src).unwrap()) {
            sources.insert(m, code_of(&std::fs::read_to_string(&f).unwrap()));
        }
    }
    let modules: BTreeSet<Vec<String>> = sources.keys().cloned().collect();
    sources
        .iter()
        .map(|(m, code)| (m.clone(), uses(m, code, &modules)))
        .collect()
}

/// A cycle in `edges`, if any, as the list of its nodes.
fn find_cycle<N: Ord + Clone>(edges: &BTreeMap<N, BTreeSet<N>>) -> Option<Vec<N>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        Open,
        Done,
    }
    fn visit<N: Ord + Clone>(
        n: &N,
        edges: &BTreeMap<N, BTreeSet<N>>,
        marks: &mut BTreeMap<N, Mark>,
        path: &mut Vec<N>,
    ) -> Option<Vec<N>> {
        match marks.get(n) {
            Some(Mark::Done) => return None,
            Some(Mark::Open) => {
                let start = path.iter().position(|p| p == n).unwrap();
                let mut cycle = path[start..].to_vec();
                cycle.push(n.clone());
                return Some(cycle);
            }
            None => {}
        }
        marks.insert(n.clone(), Mark::Open);
        path.push(n.clone());
        for m in edges.get(n).into_iter().flatten() {
            if let Some(c) = visit(m, edges, marks, path) {
                return Some(c);
            }
        }
        path.pop();
        marks.insert(n.clone(), Mark::Done);
        None
    }
    let mut marks = BTreeMap::new();
    for n in edges.keys() {
        if let Some(c) = visit(n, edges, &mut marks, &mut Vec::new()) {
            return Some(c);
        }
    }
    None
}

fn show(cycle: &[Vec<String>]) -> String {
    cycle
        .iter()
        .map(|m| {
            if m.is_empty() {
                "crate".to_owned()
            } else {
                m.join("::")
            }
        })
        .collect::<Vec<_>>()
        .join(" → ")
}

#[test]
fn no_module_uses_one_that_uses_it_back() {
    let g = graph();
    assert!(g.len() > 20, "found only {} modules", g.len());
    if let Some(c) = find_cycle(&g) {
        panic!("module cycle: {}", show(&c));
    }
}

#[test]
fn sibling_modules_taken_whole_form_layers() {
    let g = graph();
    let parents: BTreeSet<Vec<String>> = g
        .keys()
        .filter(|m| !m.is_empty())
        .map(|m| m[..m.len() - 1].to_vec())
        .collect();
    for parent in parents {
        // Children of `parent`, and the child subtree each module falls in.
        let child_of = |m: &Vec<String>| -> Option<Vec<String>> {
            (m.len() > parent.len() && m.starts_with(&parent)).then(|| m[..=parent.len()].to_vec())
        };
        let mut edges: BTreeMap<Vec<String>, BTreeSet<Vec<String>>> = BTreeMap::new();
        for (from, tos) in &g {
            let Some(a) = child_of(from) else { continue };
            edges.entry(a.clone()).or_default();
            for to in tos {
                if let Some(b) = child_of(to)
                    && b != a
                {
                    edges.entry(a.clone()).or_default().insert(b);
                }
            }
        }
        if let Some(c) = find_cycle(&edges) {
            panic!(
                "the modules under {} use each other: {}",
                if parent.is_empty() {
                    "the crate root".to_owned()
                } else {
                    parent.join("::")
                },
                show(&c)
            );
        }
    }
}

#[test]
fn the_physics_knows_nothing_of_the_ui() {
    let g = graph();
    for (m, tos) in &g {
        if m.first().map(String::as_str) == Some("physics") {
            for t in tos {
                assert_eq!(
                    t.first().map(String::as_str),
                    Some("physics"),
                    "{} uses {}",
                    m.join("::"),
                    t.join("::")
                );
            }
        }
    }
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/physics");
    let mut stack = vec![src];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let code = code_of(&std::fs::read_to_string(&p).unwrap());
                for ui in ["egui", "eframe", "web_sys", "wasm_bindgen"] {
                    assert!(
                        !code.contains(&format!("{ui}::")),
                        "{} uses {ui}",
                        p.display()
                    );
                }
            }
        }
    }
}

/// The checker itself finds a planted cycle.
#[test]
fn a_cycle_is_found() {
    let n = |s: &str| vec![s.to_owned()];
    let mut edges = BTreeMap::new();
    edges.insert(n("a"), BTreeSet::from([n("b")]));
    edges.insert(n("b"), BTreeSet::from([n("c")]));
    edges.insert(n("c"), BTreeSet::from([n("a")]));
    assert_eq!(find_cycle(&edges).map(|c| c.len()), Some(4));
    edges.insert(n("c"), BTreeSet::new());
    assert_eq!(find_cycle(&edges), None);
}
