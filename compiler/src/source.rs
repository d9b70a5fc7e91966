//! Source files, positions and macro expansions.
//!
//! Every position in the compiler is one `u32` in a single global space (rustc's `BytePos`
//! idea), so AST spans are two integers and lalrpop can use them as its `Location`:
//!
//! * **real** positions `< VIRT_BASE`: byte `p - file.base` of a loaded file. Files are laid out
//!   one after the other with a one-byte gap, so the end of one file is never the start of the next.
//! * **virtual** positions `>= VIRT_BASE`: one per token produced by a macro expansion (clang's
//!   macro SLocEntries). `virt[p - VIRT_BASE]` records where the token was spelled (in the
//!   `#define` line) and which expansion produced it; the expansion records its call site.
//!
//! A span whose ends lie in different expansions is widened to the innermost context both share
//! ([`SourceMap::resolve`]), so `a + SQ(b)` covers the source text `a + SQ(b)` and an error in
//! the body of `SQ` points at the `#define`, with the call site as a secondary label.

use codespan_reporting::files::{Error as FilesError, Files};
use std::ops::Range;
use std::path::PathBuf;

/// Positions at or above this are virtual (macro-expanded tokens).
pub const VIRT_BASE: u32 = 0x8000_0000;
/// Files larger than this are refused, which keeps real positions below [`VIRT_BASE`].
pub const MAX_FILE_BYTES: usize = 16 << 20;

/// A half-open range of global positions.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Span {
    /// First position.
    pub lo: u32,
    /// One past the last position.
    pub hi: u32,
}

impl Span {
    /// A span from `lo` to `hi`.
    pub fn new(lo: u32, hi: u32) -> Span {
        Span { lo, hi: hi.max(lo) }
    }
    /// The span covering both.
    pub fn to(self, other: Span) -> Span {
        Span::new(self.lo.min(other.lo), self.hi.max(other.hi))
    }
    /// The empty span at the end of this one.
    pub fn end(self) -> Span {
        Span::new(self.hi, self.hi)
    }
}

/// Index of a loaded file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FileId(pub u32);

/// Index of a macro expansion.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ExpId(pub u32);

/// One loaded file.
#[derive(Debug)]
pub struct SourceFile {
    /// The name diagnostics print.
    pub name: String,
    /// Where it was read from (canonical when it could be canonicalised).
    pub path: PathBuf,
    /// Its text. Invalid UTF-8 was replaced by U+FFFD when it was read.
    pub text: String,
    /// Global position of byte 0.
    pub base: u32,
    line_starts: Vec<usize>,
}

/// One macro expansion.
#[derive(Debug, Clone)]
pub struct Expansion {
    /// The macro's name.
    pub name: String,
    /// The invocation: the macro name up to the closing `)` of its arguments.
    pub call: Span,
    /// The macro's name in its `#define`.
    pub def: Span,
}

#[derive(Debug, Clone, Copy)]
struct VirtTok {
    spelling: Span,
    exp: ExpId,
}

/// A span resolved to text in one file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Resolved {
    /// The file.
    pub file: FileId,
    /// Byte range in the file.
    pub range: Range<usize>,
    /// Innermost macro expansion the text belongs to (its body), if any.
    pub expansion: Option<ExpId>,
}

/// All files and expansions of one compilation.
#[derive(Debug, Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
    expansions: Vec<Expansion>,
    virt: Vec<VirtTok>,
    next_base: u32,
}

impl SourceMap {
    /// An empty map.
    pub fn new() -> SourceMap {
        SourceMap::default()
    }

    /// Add a file. Returns `None` if it would not fit in the real position space.
    pub fn add_file(&mut self, name: String, path: PathBuf, text: String) -> Option<FileId> {
        if text.len() > MAX_FILE_BYTES {
            return None;
        }
        let base = self.next_base;
        let end = (base as u64) + text.len() as u64 + 1;
        if end >= VIRT_BASE as u64 {
            return None;
        }
        self.next_base = end as u32;
        let mut line_starts = vec![0];
        line_starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        self.files.push(SourceFile {
            name,
            path,
            text,
            base,
            line_starts,
        });
        Some(FileId(self.files.len() as u32 - 1))
    }

    /// The file.
    pub fn file(&self, id: FileId) -> &SourceFile {
        &self.files[id.0 as usize]
    }

    /// All files, in load order.
    pub fn files(&self) -> impl Iterator<Item = (FileId, &SourceFile)> {
        self.files
            .iter()
            .enumerate()
            .map(|(i, f)| (FileId(i as u32), f))
    }

    /// The span of bytes `lo..hi` of a file.
    pub fn span_in(&self, id: FileId, lo: usize, hi: usize) -> Span {
        let base = self.file(id).base;
        Span::new(base + lo as u32, base + hi as u32)
    }

    /// Record an expansion.
    pub fn add_expansion(&mut self, e: Expansion) -> ExpId {
        self.expansions.push(e);
        ExpId(self.expansions.len() as u32 - 1)
    }

    /// The expansion.
    pub fn expansion(&self, id: ExpId) -> &Expansion {
        &self.expansions[id.0 as usize]
    }

    /// A fresh virtual position for a token spelled at `spelling` inside expansion `exp`.
    /// Returns `None` once the virtual space is exhausted (the preprocessor's token limit
    /// stops long before that).
    pub fn add_virtual(&mut self, spelling: Span, exp: ExpId) -> Option<Span> {
        let idx = self.virt.len() as u64;
        if VIRT_BASE as u64 + idx + 1 >= u32::MAX as u64 {
            return None;
        }
        self.virt.push(VirtTok { spelling, exp });
        let p = VIRT_BASE + idx as u32;
        Some(Span::new(p, p + 1))
    }

    /// The file containing real position `p` (the one whose text or end it falls in).
    pub fn file_of(&self, p: u32) -> Option<FileId> {
        if p >= VIRT_BASE || self.files.is_empty() {
            return None;
        }
        let i = self.files.partition_point(|f| f.base <= p);
        if i == 0 {
            return None;
        }
        Some(FileId(i as u32 - 1))
    }

    /// The expansion a position belongs to (`None` for real positions).
    fn context(&self, p: u32) -> Option<ExpId> {
        if p < VIRT_BASE {
            None
        } else {
            self.virt.get((p - VIRT_BASE) as usize).map(|v| v.exp)
        }
    }

    fn virt_tok(&self, p: u32) -> Option<VirtTok> {
        if p < VIRT_BASE {
            None
        } else {
            self.virt.get((p - VIRT_BASE) as usize).copied()
        }
    }

    /// The chain of expansions from `ctx` outwards.
    fn ancestors(&self, mut ctx: Option<ExpId>) -> Vec<Option<ExpId>> {
        let mut out = vec![ctx];
        // An expansion's call site is always older than the expansion itself, so this ends;
        // the bound is only a guard against a corrupted map.
        while let Some(e) = ctx {
            if out.len() > self.expansions.len() + 1 {
                break;
            }
            ctx = self.context(self.expansion(e).call.lo);
            out.push(ctx);
        }
        out
    }

    /// Lift position `p` (as the start or the end of a range) into context `target`.
    fn lift(&self, mut lo: u32, mut hi: u32, target: Option<ExpId>) -> (u32, u32) {
        let mut guard = 0;
        while self.context(lo) != target && guard <= self.expansions.len() {
            match self.context(lo) {
                Some(e) => {
                    let call = self.expansion(e).call;
                    lo = call.lo;
                    hi = call.hi;
                }
                None => break,
            }
            guard += 1;
        }
        (lo, hi)
    }

    /// Turn a span into text of one file, widening it to the innermost macro context both ends
    /// share.
    pub fn resolve(&self, span: Span) -> Option<Resolved> {
        let a = span.lo;
        let b_end = span.hi.max(span.lo);
        // The last position inside the span: for a virtual token `v` its span is `v..v+1`.
        let b = if b_end > a { b_end - 1 } else { a };
        let ctx_a = self.ancestors(self.context(a));
        let ctx_b = self.ancestors(self.context(b));
        let common = ctx_a.iter().find(|c| ctx_b.contains(c)).copied().flatten();
        let (alo, ahi) = self.lift(a, a + 1, common);
        let (blo, bhi) = self.lift(b, b_end.max(b + 1), common);
        let (alo, ahi, blo, bhi) = match common {
            None => (alo, ahi, blo, bhi),
            Some(_) => {
                let sa = self.virt_tok(alo).map(|v| v.spelling)?;
                let sb = self.virt_tok(blo).map(|v| v.spelling).unwrap_or(sa);
                (sa.lo, sa.hi, sb.lo, sb.hi)
            }
        };
        let file = self.file_of(alo)?;
        let f = self.file(file);
        let lo = (alo - f.base) as usize;
        let hi_candidate = if self.file_of(blo) == Some(file) && bhi >= alo {
            bhi
        } else {
            ahi
        };
        let hi = ((hi_candidate.saturating_sub(f.base)) as usize)
            .min(f.text.len())
            .max(lo);
        let lo = lo.min(f.text.len());
        Some(Resolved {
            file,
            range: lo..hi,
            expansion: common,
        })
    }

    /// The outermost call site of the expansions `span` is inside, as written in a real file,
    /// with the names of the macros from the outermost inwards.
    pub fn expansion_chain(&self, exp: ExpId) -> (Span, Vec<String>) {
        let mut names = vec![];
        let mut e = exp;
        let mut call;
        loop {
            let x = self.expansion(e);
            names.push(x.name.clone());
            call = x.call;
            match self.context(call.lo) {
                Some(p) if names.len() <= self.expansions.len() => e = p,
                _ => break,
            }
        }
        names.reverse();
        (call, names)
    }

    /// `(file name, 1-based line, 1-based column)` of the start of a span.
    pub fn line_col(&self, span: Span) -> Option<(String, usize, usize)> {
        let r = self.resolve(span)?;
        let f = self.file(r.file);
        let line = f.line_starts.partition_point(|&s| s <= r.range.start) - 1;
        let col = f.text[f.line_starts[line]..r.range.start.min(f.text.len())]
            .chars()
            .count()
            + 1;
        Some((f.name.clone(), line + 1, col))
    }

    /// The source text of a span (after resolution).
    pub fn text(&self, span: Span) -> &str {
        match self.resolve(span) {
            Some(r) => {
                let t = &self.file(r.file).text;
                t.get(r.range.clone()).unwrap_or("")
            }
            None => "",
        }
    }

    /// Where a virtual token was spelled (identity for real positions).
    pub fn spelling(&self, span: Span) -> Span {
        match self.virt_tok(span.lo) {
            Some(v) => v.spelling,
            None => span,
        }
    }

    /// The expansion a token position belongs to.
    pub fn expansion_of(&self, span: Span) -> Option<ExpId> {
        self.context(span.lo)
    }
}

impl<'a> Files<'a> for SourceMap {
    type FileId = FileId;
    type Name = String;
    type Source = &'a str;

    fn name(&'a self, id: FileId) -> Result<String, FilesError> {
        self.files
            .get(id.0 as usize)
            .map(|f| f.name.clone())
            .ok_or(FilesError::FileMissing)
    }

    fn source(&'a self, id: FileId) -> Result<&'a str, FilesError> {
        self.files
            .get(id.0 as usize)
            .map(|f| f.text.as_str())
            .ok_or(FilesError::FileMissing)
    }

    fn line_index(&'a self, id: FileId, byte_index: usize) -> Result<usize, FilesError> {
        let f = self
            .files
            .get(id.0 as usize)
            .ok_or(FilesError::FileMissing)?;
        Ok(f.line_starts.partition_point(|&s| s <= byte_index) - 1)
    }

    fn line_range(&'a self, id: FileId, line_index: usize) -> Result<Range<usize>, FilesError> {
        let f = self
            .files
            .get(id.0 as usize)
            .ok_or(FilesError::FileMissing)?;
        let start = *f
            .line_starts
            .get(line_index)
            .ok_or(FilesError::LineTooLarge {
                given: line_index,
                max: f.line_starts.len() - 1,
            })?;
        let end = f
            .line_starts
            .get(line_index + 1)
            .copied()
            .unwrap_or(f.text.len());
        Ok(start..end)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn real_spans_resolve_to_their_bytes() {
        let mut sm = SourceMap::new();
        let a = sm
            .add_file("a.c".into(), "a.c".into(), "int x;\nint y;\n".into())
            .unwrap();
        let b = sm
            .add_file("b.c".into(), "b.c".into(), "float z;".into())
            .unwrap();
        let s = sm.span_in(b, 6, 7);
        assert_eq!(sm.resolve(s).unwrap().range, 6..7);
        assert_eq!(sm.resolve(s).unwrap().file, b);
        assert_eq!(
            sm.line_col(sm.span_in(a, 11, 12)),
            Some(("a.c".into(), 2, 5))
        );
        assert_eq!(sm.text(sm.span_in(a, 0, 3)), "int");
    }

    #[test]
    fn mixed_spans_widen_to_the_call_site() {
        // #define SQ(x) ((x)*(x))
        // a + SQ(b)
        let src = "#define SQ(x) ((x)*(x))\na + SQ(b)\n";
        let mut sm = SourceMap::new();
        let f = sm.add_file("m.c".into(), "m.c".into(), src.into()).unwrap();
        let call = sm.span_in(f, 28, 33); // SQ(b)
        let e = sm.add_expansion(Expansion {
            name: "SQ".into(),
            call,
            def: sm.span_in(f, 8, 10),
        });
        let open = sm.add_virtual(sm.span_in(f, 14, 15), e).unwrap();
        let close = sm.add_virtual(sm.span_in(f, 22, 23), e).unwrap();
        let a = sm.span_in(f, 24, 25);
        let r = sm.resolve(Span::new(a.lo, close.hi)).unwrap();
        assert_eq!(&src[r.range.clone()], "a + SQ(b)");
        assert_eq!(r.expansion, None);
        let r = sm.resolve(Span::new(open.lo, close.hi)).unwrap();
        assert_eq!(&src[r.range.clone()], "((x)*(x))");
        assert_eq!(r.expansion, Some(e));
        assert_eq!(sm.expansion_chain(e).1, vec!["SQ".to_string()]);
    }
}
