//! Which identifiers are typedef names: the "lexer hack", done between the token vector and
//! the parser.
//!
//! C's grammar needs to know whether `T` in `T * x;` names a type. The parser is LR(1) and
//! pulls tokens lazily, so the token stream ([`Classify`]) turns an `Ident` into a
//! [`Token::TypeName`] when, at the moment the parser pulls it, the name is a typedef name in
//! the innermost scope that declares it. The two halves of the bookkeeping are split by who
//! knows what:
//!
//! * **Names** come from the parser: the grammar actions that complete a declarator (a
//!   declaration's `DeclHead`/`MoreDecl`, an enumerator, a parameter) call [`TypeNames`]. Those
//!   actions run with the token after the declarator (`;` `,` `=` `{` `)`) as lookahead, never
//!   an identifier, so the next identifier is classified after the name is known.
//! * **Scopes** come from the tokens, because a reduction at `}` runs only after the parser
//!   has pulled (and classified) the token after it. The stream knows the whole token vector,
//!   so it opens a scope before the token after each `{` (except a struct, union or enum
//!   body's: enumerators belong to the enclosing scope), closes it before the token after the matching
//!   `}`, and gives a `for` statement a scope from after its `(` to the end of its body (found
//!   by a token-level statement scan). Parameter names wait in `params` until the next token
//!   is known: after `) {` they enter the body's scope (C puts parameters there), after `)`
//!   and anything else they are dropped (a prototype's parameters go out of scope).
//!
//! Sema keeps its own scopes and is the authority on meaning; the rules here only decide how
//! the parser reads a name, and follow the same C scopes. The grammar, for its part, accepts a
//! type name as a declarator's name once the specifiers hold a type specifier (`int T;` shadows
//! a typedef `T`), and as a tag, member or enumerator name.

use super::ast::{DeclSpec, DeclSpecs, Declarator, Ident, StorageClass};
use super::token::Token;
use crate::pp::Tok;
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

/// The scopes of ordinary identifiers as the parser sees them: name → is a typedef name.
#[derive(Debug)]
pub struct TypeNames {
    state: RefCell<State>,
}

#[derive(Debug)]
struct State {
    scopes: Vec<HashMap<Rc<str>, bool>>,
    /// Parameter names of the function declarator just parsed.
    params: Vec<Rc<str>>,
}

impl Default for TypeNames {
    fn default() -> Self {
        TypeNames {
            state: RefCell::new(State {
                scopes: vec![HashMap::new()],
                params: vec![],
            }),
        }
    }
}

impl TypeNames {
    /// A declaration's declarator is complete: its name is a typedef name if the specifiers
    /// say `typedef`, an ordinary identifier (which hides an outer typedef name) otherwise.
    pub fn declare(&self, specs: &DeclSpecs, d: &Declarator) {
        let typedef = specs
            .items
            .iter()
            .any(|(s, _)| matches!(s, DeclSpec::Storage(StorageClass::Typedef)));
        if let Some(n) = &d.name {
            self.bind(n, typedef);
        }
    }

    /// An enumerator: an ordinary identifier of the enclosing scope.
    pub fn declare_ordinary(&self, n: &Ident) {
        self.bind(n, false);
    }

    /// A parameter: in scope in the function body, if one follows.
    pub fn declare_param(&self, d: &Declarator) {
        if let Some(n) = &d.name {
            self.state.borrow_mut().params.push(n.name.clone());
        }
    }

    fn bind(&self, n: &Ident, typedef: bool) {
        let mut st = self.state.borrow_mut();
        if let Some(s) = st.scopes.last_mut() {
            s.insert(n.name.clone(), typedef);
        }
    }

    fn is_typedef(&self, name: &str) -> bool {
        let st = self.state.borrow();
        st.scopes
            .iter()
            .rev()
            .find_map(|s| s.get(name))
            .copied()
            .unwrap_or(false)
    }

    fn open(&self, with_params: bool) {
        let mut st = self.state.borrow_mut();
        let mut scope = HashMap::new();
        if with_params {
            for p in std::mem::take(&mut st.params) {
                scope.insert(p, false);
            }
        }
        st.scopes.push(scope);
    }

    fn close(&self) {
        let mut st = self.state.borrow_mut();
        if st.scopes.len() > 1 {
            st.scopes.pop();
        }
    }

    fn drop_params(&self) {
        self.state.borrow_mut().params.clear();
    }
}

/// The parser's token stream: `(lo, token, hi)` with typedef names classified.
pub struct Classify<'a> {
    toks: &'a [Tok],
    names: &'a TypeNames,
    next: usize,
    /// Per token index: scopes to close, then whether to open one, before yielding it.
    closes: Vec<u32>,
    opens: Vec<bool>,
}

impl<'a> Classify<'a> {
    /// A stream over `toks` feeding and reading `names`.
    pub fn new(toks: &'a [Tok], names: &'a TypeNames) -> Self {
        let n = toks.len();
        let (mut closes, mut opens) = (vec![0u32; n + 1], vec![false; n + 1]);
        let matching = match_brackets(toks);
        for (i, t) in toks.iter().enumerate() {
            match t.tok {
                Token::LBrace if !tag_body(toks, i) => {
                    opens[i + 1] = true;
                    if let Some(j) = matching[i] {
                        closes[j + 1] += 1;
                    }
                }
                Token::KwFor if matches!(toks.get(i + 1).map(|t| &t.tok), Some(Token::LParen)) => {
                    opens[i + 2] = true;
                    let body = matching[i + 1].map_or(n, |j| j + 1);
                    let end = stmt_end(toks, &matching, body);
                    closes[(end + 1).min(n)] += 1;
                }
                _ => {}
            }
        }
        Classify {
            toks,
            names,
            next: 0,
            closes,
            opens,
        }
    }
}

impl Iterator for Classify<'_> {
    type Item = Result<(u32, Token, u32), super::actions::ParseFail>;

    fn next(&mut self) -> Option<Self::Item> {
        let i = self.next;
        let t = self.toks.get(i)?;
        self.next += 1;
        for _ in 0..self.closes[i] {
            self.names.close();
        }
        let prev = i.checked_sub(1).map(|p| &self.toks[p].tok);
        if self.opens[i] {
            self.names.open(prev == Some(&Token::LBrace));
        } else if prev == Some(&Token::RParen) && t.tok != Token::LBrace {
            self.names.drop_params();
        }
        let tok = match &t.tok {
            Token::Ident(n) if self.names.is_typedef(n) => Token::TypeName(n.clone()),
            other => other.clone(),
        };
        Some(Ok((t.span.lo, tok, t.span.hi)))
    }
}

/// `enum {`, `struct tag {` and the like: a tag's body opens no scope (enumerators declared
/// in it, even inside a struct, belong to the enclosing scope; members are not ordinary names).
fn tag_body(toks: &[Tok], i: usize) -> bool {
    let at = |k: usize| i.checked_sub(k).map(|k| &toks[k].tok);
    let tag_kw =
        |t: Option<&Token>| matches!(t, Some(Token::KwEnum | Token::KwStruct | Token::KwUnion));
    tag_kw(at(1)) || (matches!(at(1), Some(Token::Ident(_))) && tag_kw(at(2)))
}

/// For each opening bracket, the index of its closing one (if the brackets balance there).
fn match_brackets(toks: &[Tok]) -> Vec<Option<usize>> {
    let mut out = vec![None; toks.len()];
    let mut stack: Vec<usize> = vec![];
    for (i, t) in toks.iter().enumerate() {
        match t.tok {
            Token::LParen | Token::LBracket | Token::LBrace => stack.push(i),
            Token::RParen | Token::RBracket | Token::RBrace => {
                if let Some(o) = stack.pop() {
                    out[o] = Some(i);
                }
            }
            _ => {}
        }
    }
    out
}

/// The index of the last token of the statement that starts at `i` (a token-level scan,
/// exact for valid statements, some index for invalid ones). Iterative: `else if` chains and
/// nested loops without braces may be long.
fn stmt_end(toks: &[Tok], matching: &[Option<usize>], mut i: usize) -> usize {
    enum Open {
        If,
        Do,
    }
    let n = toks.len();
    let tok = |k: usize| toks.get(k).map(|t| &t.tok);
    let close = |k: usize| match tok(k) {
        Some(Token::LParen) => matching[k].unwrap_or(n),
        _ => k,
    };
    let mut open: Vec<Open> = vec![];
    loop {
        // Statement prefixes: each is followed by the statement it governs.
        let end = match tok(i) {
            None => return n.saturating_sub(1),
            Some(Token::KwIf) => {
                open.push(Open::If);
                i = close(i + 1) + 1;
                continue;
            }
            Some(Token::KwWhile | Token::KwFor | Token::KwSwitch) => {
                i = close(i + 1) + 1;
                continue;
            }
            Some(Token::KwDo) => {
                open.push(Open::Do);
                i += 1;
                continue;
            }
            Some(Token::KwCase) => {
                i = case_colon(toks, matching, i + 1) + 1;
                continue;
            }
            Some(Token::KwDefault) => {
                i += 2;
                continue;
            }
            Some(Token::Ident(_)) if tok(i + 1) == Some(&Token::Colon) => {
                i += 2;
                continue;
            }
            Some(Token::LBrace) => matching[i].unwrap_or(n),
            Some(_) => semicolon(toks, matching, i),
        };
        // A statement ended at `end`: finish the constructs it completes.
        let mut end = end;
        loop {
            match open.pop() {
                None => return end.min(n.saturating_sub(1)),
                Some(Open::If) if tok(end + 1) == Some(&Token::KwElse) => {
                    i = end + 2;
                    break;
                }
                Some(Open::If) => {}
                // `do S while ( ... ) ;`
                Some(Open::Do) => end = close(end + 2) + 1,
            }
        }
    }
}

/// The first `;` or `}` at bracket depth 0 from `i`, skipping nested brackets.
fn semicolon(toks: &[Tok], matching: &[Option<usize>], i: usize) -> usize {
    scan_to(toks, matching, i, |_| false)
}

/// The `:` that ends a `case` label's expression (which may hold `?:` pairs), or the first
/// `;` or `}` at bracket depth 0.
fn case_colon(toks: &[Tok], matching: &[Option<usize>], i: usize) -> usize {
    let mut questions = 0u32;
    scan_to(toks, matching, i, |t| match t {
        Token::Question => {
            questions += 1;
            false
        }
        Token::Colon if questions == 0 => true,
        Token::Colon => {
            questions -= 1;
            false
        }
        _ => false,
    })
}

/// The first token from `i` at bracket depth 0 that is `;`, `}` or accepted by `stop`
/// (which sees every depth-0 token in order), skipping nested brackets; the end if none.
fn scan_to(toks: &[Tok], matching: &[Option<usize>], mut i: usize, mut stop: impl FnMut(&Token) -> bool) -> usize {
    while let Some(t) = toks.get(i) {
        match t.tok {
            Token::Semi | Token::RBrace => return i,
            Token::LParen | Token::LBracket | Token::LBrace => {
                i = matching[i].unwrap_or(toks.len());
            }
            ref other if stop(other) => return i,
            _ => {}
        }
        i += 1;
    }
    toks.len()
}

#[cfg(test)]
mod tests {
    use crate::syntax::parse::tests::parse_str;

    fn ok(src: &str) -> String {
        let (ast, msgs) = parse_str(src);
        assert!(msgs.is_empty(), "{src}\n{msgs:?}");
        ast
    }

    fn syntax_errors(src: &str) -> usize {
        parse_str(src)
            .1
            .iter()
            .filter(|m| m.starts_with("E020"))
            .count()
    }

    #[test]
    fn a_typedef_name_starts_a_declaration() {
        let ast = ok("typedef int T; void f(void) { T * x; x = 0; }");
        assert!(ast.contains("specs typename T"), "{ast}");
        assert!(ast.contains("declarator * x"), "{ast}");
    }

    #[test]
    fn a_variable_hides_a_typedef_name_until_its_block_ends() {
        let ast = ok("typedef int T; void f(void) { { int T = 2; T * 3; } T * y; y = 0; }");
        assert!(ast.contains("binary * "), "{ast}");
        assert!(ast.contains("declarator * y"), "{ast}");
        // ... and the other way round.
        ok("int T; void f(void) { { typedef float T; T x; x = 1; } T = 2; }");
        assert_eq!(
            syntax_errors("void f(void) { { typedef float U; } U x; }"),
            1
        );
        // Also when the enum is inside a struct.
        ok("typedef int T; struct S { enum { T = 1 } k; }; int x = T * 2;");
    }

    #[test]
    fn parameters_are_in_scope_in_the_body_only() {
        let ast = ok("typedef int T; int f(int T) { return T * 2; }");
        assert!(ast.contains("binary * "), "{ast}");
        // A prototype's parameter names go out of scope at its end.
        let ast = ok("typedef int T; int g(int T); T * p;");
        assert!(ast.contains("declarator * p"), "{ast}");
    }

    #[test]
    fn a_function_pointer_parameters_names_stay_in_its_prototype() {
        // `T` names a parameter of `g`'s type only: in the body it is the typedef again, and
        // `g` itself is in scope.
        let ast = ok("typedef int T; int f(int (*g)(int T)) { T * p; p = 0; return g(1); }");
        assert!(ast.contains("declarator * p"), "{ast}");
        ok("typedef int T; float (*table[2])(T); T x;");
    }

    #[test]
    fn a_for_declaration_is_scoped_to_the_loop() {
        let src = "typedef int T; void f(void) { for (int T = 0; T < 2; T++) if (T) T * 2; else T - 1; T * q; q = 0; }";
        let ast = ok(src);
        assert!(ast.contains("declarator * q"), "{ast}");
        ok("typedef int T; void f(void) { for (int T = 0; T < 2; T++) { T++; } T z; z = 0; }");
        ok("typedef int T; void f(void) { for (int T = 0;;) do T++; while (T < 3); T w; w = 0; }");
        ok(
            "typedef int T; void f(void) { for (int T = 0;;) for (;;) while (T) break; T w; w = 0; }",
        );
    }

    #[test]
    fn enumerators_belong_to_the_enclosing_scope() {
        ok("typedef int T; void f(void) { enum { T = 1 }; int x = T * 2; (void)x; }");
        assert_eq!(
            syntax_errors("typedef int T; void f(void) { { enum E { T }; } int x = T; }"),
            1
        );
    }

    #[test]
    fn typedef_names_as_tags_members_and_declarator_names() {
        ok(
            "typedef struct Ray Ray; struct Ray { Ray *next; int Ray; }; \
            void f(Ray *r) { r->Ray = 1; } Ray Ray2; typedef int T; T T;",
        );
    }
}
