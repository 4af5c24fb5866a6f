//! Where each hole sits in the RON text, so that a finding reads `pattern.ron:12:5`.
//!
//! ron 0.12 has no `Spanned` type, so this is a small scanner of its own: it walks the text
//! skipping comments (line and nested block), strings (escaped, raw and byte) and
//! character literals, keeps a stack of brackets, and records the position of every
//! top-level field, every entry of the `holes` list and every field inside an entry. It
//! runs on text that ron has already accepted, so it only has to find, not to judge.

use super::finding::Finding;

/// A 1-based line and column (columns in characters), as ron reports them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct TextPos {
    /// Line, from 1.
    pub line: usize,
    /// Column, from 1.
    pub column: usize,
}

/// Where one hole entry and its fields are.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct HoleSpan {
    /// The first token of the entry (`Hole(` or `(`).
    pub entry: TextPos,
    /// Each field name of the entry and where it starts.
    pub fields: Vec<(String, TextPos)>,
}

/// Positions in one pattern text.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SourceMap {
    /// The start of the pattern value.
    pub start: TextPos,
    /// Each top-level field name and where it starts.
    pub fields: Vec<(String, TextPos)>,
    /// One span per hole entry, in order.
    pub holes: Vec<HoleSpan>,
}

impl SourceMap {
    /// Where a finding should point: its hole's field, its hole, the pattern field, or the
    /// start of the pattern, whichever is known first.
    pub fn locate(&self, finding: &Finding) -> TextPos {
        let field_in = |fields: &[(String, TextPos)], name: &str| {
            fields.iter().find(|(n, _)| n == name).map(|(_, p)| *p)
        };
        match (finding.hole.and_then(|i| self.holes.get(i)), finding.field) {
            (Some(h), Some(f)) => field_in(&h.fields, f).unwrap_or(h.entry),
            (Some(h), None) => h.entry,
            (None, Some(f)) => field_in(&self.fields, f).unwrap_or(self.start),
            (None, None) => self.start,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Ident(String),
    Punct(char),
    Other,
}

/// Scans `text` for the positions of the pattern's fields and hole entries.
pub fn map_source(text: &str) -> SourceMap {
    let toks = tokens(text);
    let mut map = SourceMap::default();
    let mut stack: Vec<char> = Vec::new();
    let mut started = false;
    let mut holes_depth: Option<usize> = None;
    let mut expect_holes_list = false;
    let mut expect_entry = false;
    for (i, (tok, pos)) in toks.iter().enumerate() {
        let next_is_colon = matches!(toks.get(i + 1), Some((Tok::Punct(':'), _)));
        if expect_entry && !matches!(tok, Tok::Punct(']') | Tok::Punct(',')) {
            map.holes.push(HoleSpan {
                entry: *pos,
                fields: Vec::new(),
            });
            expect_entry = false;
        }
        match tok {
            Tok::Ident(name) if next_is_colon => match (stack.len(), holes_depth) {
                (1, _) if started => {
                    map.fields.push((name.clone(), *pos));
                    expect_holes_list = name == "holes";
                }
                (d, Some(h)) if d == h + 1 => {
                    if let Some(last) = map.holes.last_mut() {
                        last.fields.push((name.clone(), *pos));
                    }
                }
                _ => {}
            },
            Tok::Ident(_) if stack.is_empty() && !started => map.start = *pos,
            Tok::Punct(c @ ('(' | '[' | '{')) => {
                if stack.is_empty() && *c == '(' && !started {
                    started = true;
                    if map.start == TextPos::default() {
                        map.start = *pos;
                    }
                }
                stack.push(*c);
                if *c == '[' && expect_holes_list && stack.len() == 2 {
                    holes_depth = Some(stack.len());
                    expect_entry = true;
                }
                expect_holes_list = false;
            }
            Tok::Punct(')' | ']' | '}') => {
                if holes_depth == Some(stack.len()) {
                    holes_depth = None;
                    expect_entry = false;
                }
                stack.pop();
            }
            Tok::Punct(',') if holes_depth == Some(stack.len()) => expect_entry = true,
            _ => {}
        }
    }
    map
}

/// Where the field at `path` (names from the outermost struct in, e.g. `["planning",
/// "ik_margin_deg"]`) starts in `text`, if it is written there. Used by other loaders (the
/// rig's planning section) to point at a value that parsed but is out of range.
pub fn locate_field(text: &str, path: &[&str]) -> Option<TextPos> {
    let toks = tokens(text);
    // The field name that opened each bracket still open (None for a bare bracket).
    let mut stack: Vec<Option<String>> = Vec::new();
    let mut pending: Option<String> = None;
    for (i, (tok, pos)) in toks.iter().enumerate() {
        let next_is_colon = matches!(toks.get(i + 1), Some((Tok::Punct(':'), _)));
        match tok {
            Tok::Ident(name) if next_is_colon => {
                let mut named = stack.iter().flatten().map(String::as_str);
                let inside = path.len() == stack.iter().flatten().count() + 1
                    && path
                        .iter()
                        .take(path.len() - 1)
                        .all(|p| named.next() == Some(*p));
                if inside && path.last() == Some(&name.as_str()) {
                    return Some(*pos);
                }
                pending = Some(name.clone());
            }
            Tok::Punct('(' | '[' | '{') => stack.push(pending.take()),
            Tok::Punct(')' | ']' | '}') => {
                stack.pop();
                pending = None;
            }
            Tok::Punct(',') => pending = None,
            _ => {}
        }
    }
    None
}

/// Splits `text` into identifiers, punctuation and other tokens with their positions,
/// dropping whitespace and comments.
fn tokens(text: &str) -> Vec<(Tok, TextPos)> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let (mut i, mut line, mut col) = (0usize, 1usize, 1usize);
    // Advances over `n` characters keeping line and column.
    let advance = |i: &mut usize, line: &mut usize, col: &mut usize, n: usize| {
        for _ in 0..n {
            if *i >= chars.len() {
                return;
            }
            if chars[*i] == '\n' {
                *line += 1;
                *col = 1;
            } else {
                *col += 1;
            }
            *i += 1;
        }
    };
    while i < chars.len() {
        let c = chars[i];
        let pos = TextPos { line, column: col };
        let next = chars.get(i + 1).copied();
        if c.is_whitespace() {
            advance(&mut i, &mut line, &mut col, 1);
        } else if c == '/' && next == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                advance(&mut i, &mut line, &mut col, 1);
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0usize;
            while i < chars.len() {
                if chars[i] == '/' && chars.get(i + 1) == Some(&'*') {
                    depth += 1;
                    advance(&mut i, &mut line, &mut col, 2);
                } else if chars[i] == '*' && chars.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    advance(&mut i, &mut line, &mut col, 2);
                    if depth == 0 {
                        break;
                    }
                } else {
                    advance(&mut i, &mut line, &mut col, 1);
                }
            }
        } else if let Some(len) = raw_string_len(&chars[i..]) {
            advance(&mut i, &mut line, &mut col, len);
            out.push((Tok::Other, pos));
        } else if c == '"' || (c == 'b' && next == Some('"')) {
            advance(&mut i, &mut line, &mut col, if c == 'b' { 2 } else { 1 });
            while i < chars.len() && chars[i] != '"' {
                let step = if chars[i] == '\\' { 2 } else { 1 };
                advance(&mut i, &mut line, &mut col, step);
            }
            advance(&mut i, &mut line, &mut col, 1);
            out.push((Tok::Other, pos));
        } else if c == '\'' {
            // A character literal: 'x' or '\n' or '\u{..}'.
            advance(&mut i, &mut line, &mut col, 1);
            while i < chars.len() && chars[i] != '\'' {
                let step = if chars[i] == '\\' { 2 } else { 1 };
                advance(&mut i, &mut line, &mut col, step);
            }
            advance(&mut i, &mut line, &mut col, 1);
            out.push((Tok::Other, pos));
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                advance(&mut i, &mut line, &mut col, 1);
            }
            out.push((Tok::Ident(chars[start..i].iter().collect()), pos));
        } else if "()[]{}:,".contains(c) {
            advance(&mut i, &mut line, &mut col, 1);
            out.push((Tok::Punct(c), pos));
        } else {
            advance(&mut i, &mut line, &mut col, 1);
            out.push((Tok::Other, pos));
        }
    }
    out
}

/// The length of a raw string `r"…"`, `r#"…"#` (or `br…`) starting here, if one does.
fn raw_string_len(s: &[char]) -> Option<usize> {
    let mut i = usize::from(s.first() == Some(&'b'));
    if s.get(i) != Some(&'r') {
        return None;
    }
    i += 1;
    let hashes = s[i..].iter().take_while(|&&c| c == '#').count();
    i += hashes;
    if s.get(i) != Some(&'"') {
        return None;
    }
    i += 1;
    while i < s.len() {
        if s[i] == '"'
            && s[i + 1..]
                .iter()
                .take(hashes)
                .filter(|&&c| c == '#')
                .count()
                == hashes
        {
            return Some(i + 1 + hashes);
        }
        i += 1;
    }
    Some(s.len())
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_nested_field_is_found_and_a_comment_or_other_level_is_not() {
        let text = "Rig(\n  // ik_margin_deg: 1\n  ik_margin_deg: 2,\n  planning: Some((\n    depth: (a: 1),\n    ik_margin_deg: NaN,\n  )),\n)";
        let pos = super::locate_field(text, &["planning", "ik_margin_deg"]);
        assert_eq!(pos, Some(super::TextPos { line: 6, column: 5 }));
        assert_eq!(super::locate_field(text, &["planning", "a"]), None);
        assert_eq!(
            super::locate_field(text, &["planning", "depth", "a"]).map(|p| p.line),
            Some(5)
        );
    }

    use super::*;

    #[test]
    fn finds_holes_past_comments_strings_and_brackets_inside_them() {
        let text = r##"// holes: [ (id: "fake") ]
Pattern(
    name: "a (tricky) name, with: holes: [",
    /* holes: [ (id: "also fake"), /* nested ( */ ] */
    note: r#"raw "string" ( ["#,
    holes: [
        Hole(id: "A", kind: Cut),
        // (id: "commented out"),
        (id: "B",
           kind: Relief), Hole(id: 'x', kind: Cut),
    ],
)"##;
        let map = map_source(text);
        assert_eq!(map.start, TextPos { line: 2, column: 1 });
        let names: Vec<&str> = map.fields.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["name", "note", "holes"]);
        let entries: Vec<TextPos> = map.holes.iter().map(|h| h.entry).collect();
        assert_eq!(
            entries,
            [
                TextPos { line: 7, column: 9 },
                TextPos { line: 9, column: 9 },
                TextPos {
                    line: 10,
                    column: 27
                }
            ]
        );
        assert_eq!(
            map.holes[1].fields[1],
            (
                "kind".to_string(),
                TextPos {
                    line: 10,
                    column: 12
                }
            )
        );
    }

    #[test]
    fn an_empty_holes_list_has_no_entries() {
        assert!(
            map_source("(name: \"x\", holes: [ ], round_mm: 1.0)")
                .holes
                .is_empty()
        );
        assert!(map_source("(holes: [ // none\n])").holes.is_empty());
    }
}
