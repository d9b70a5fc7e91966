//! The registry of diagnostic codes. Each code has a title (what `traxcc --explain` prints
//! first) and a paragraph; `docs/diagnostics.md` has a section per code and a test keeps the
//! two in step.
//!
//! Ranges: `E00xx` characters and literals, `E01xx` preprocessor, `E02xx` syntax, `E1xxx`
//! semantic, `E2xxx` what TRaX kernels may not do, `Wxxxx` warnings.

/// A diagnostic code such as `E1001`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Code(pub &'static str);

impl std::fmt::Display for Code {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.0)
    }
}

macro_rules! codes {
    ($( $name:ident : $title:literal, $explain:literal; )*) => {
        $( #[doc = $title] pub const $name: Code = Code(stringify!($name)); )*
        /// Every code with its title and explanation.
        pub const ALL: &[(Code, &str, &str)] = &[ $( ($name, $title, $explain), )* ];
    };
}

codes! {
    // ---- characters and literals ----
    E0001: "unexpected character",
        "A byte that starts no C token (for example `@`, `$`, a backtick or a non-ASCII byte outside a comment).";
    E0002: "unterminated block comment",
        "A `/*` comment has no closing `*/` before the end of the file.";
    E0003: "unterminated string or character literal",
        "A string or character literal is not closed before the end of the line.";
    E0004: "invalid numeric literal",
        "The token looks like a number but is not a valid C integer or floating constant (bad digit, bad suffix, missing exponent digits, hex floating constants).";
    E0005: "integer literal too large",
        "The value does not fit in 32 bits, or a decimal constant without a `u` suffix does not fit in `int` (or `long`, with an `l` suffix): `long` has 32 bits on TRaX, so C would give the constant type `long long`, which traxcc does not have. Write a `u` suffix for an unsigned constant.";
    E0006: "floating literal out of range",
        "The value overflows `float` (becomes infinity). traxcc gives unsuffixed floating constants type `float`.";
    E0007: "invalid character literal",
        "Empty, multi-character or unknown-escape character literals, and unknown escapes in string literals (outside the format of `printf`, whose escapes are E1032).";
    // ---- preprocessor ----
    E0101: "unknown preprocessor directive",
        "Only `#include #define #undef #if #ifdef #ifndef #elif #else #endif #pragma #error #warning` and the null directive `#` are recognised.";
    E0102: "malformed preprocessor directive",
        "The directive is missing its name or has extra or wrong tokens.";
    E0103: "include file not found",
        "The file named by `#include` is not in the including file's directory, any `-I` directory, or the runtime directory.";
    E0104: "conditional directives do not match",
        "An `#else`, `#elif` or `#endif` without an `#if`, a second `#else`, or an `#if` whose `#endif` is missing.";
    E0105: "wrong macro invocation",
        "A function-like macro was invoked with the wrong number of arguments, or its argument list is not closed.";
    E0106: "preprocessor limit exceeded",
        "Macro expansion or `#include` nesting is too deep, or an expansion produced too many tokens (for example by exponential self-reference). The limits are in docs/kernel-language.md.";
    E0107: "#error directive",
        "The source asked for compilation to fail with `#error`.";
    E0108: "invalid #if expression",
        "The controlling expression of `#if`/`#elif` is not an integer constant expression after macro expansion.";
    E0109: "unsupported preprocessor feature",
        "`#line` is not supported.";
    E0110: "cannot read source file",
        "The input or an included file cannot be read, or is larger than 16 MiB.";
    E0111: "misused macro operator",
        "In a function-like macro's replacement list `#` must be followed by a parameter name (`#define STR(x) #x`); `##` needs a token on both sides, so it cannot begin or end a replacement list; `__VA_ARGS__` may only appear in a macro declared with `...` (`#define LOG(...) printf(__VA_ARGS__)`) and cannot be a parameter name (C99 6.10.3).";
    E0112: "invalid token pasting",
        "`##` joins the spellings of the tokens on its two sides, and the result must be one preprocessing token (C99 6.10.3.3): `x ## 1` gives `x1` and `- ## >` gives `->`, but `+ ## -`, `) ## (` or two string literals do not. To put two tokens side by side, leave out the `##`.";
    // ---- syntax ----
    E0201: "syntax error",
        "The parser found a token that cannot continue the program here. When a `;` would let it continue (a statement or declaration that ends without one, as in `int n = 4` followed by `for`), the error says \"expected `;`\" and points where the `;` belongs, and parsing goes on as if it were there. Otherwise the parser skips to the next `;` or `}` and goes on, so later errors are reported too.";
    E0202: "unexpected end of file",
        "The file ends in the middle of a declaration, statement or expression.";
    E0203: "nesting too deep",
        "Expressions, statements, brackets or declarators nest deeper than traxcc's limit of 256 levels. Split the expression or the function.";
    // ---- semantic ----
    E1001: "use of undeclared identifier",
        "The name is not declared in any enclosing scope.";
    E1002: "conflicting or repeated declaration",
        "The name was already declared in this scope with a different meaning or type (an object, function, typedef name or enumerator), a function, struct or enum is defined twice, or a tag declared as a struct is used as an enum or the other way round (they share one namespace).";
    E1003: "mismatched types",
        "A value of one type is used where an incompatible type is needed (assignment, initialisation, argument, return value).";
    E1004: "invalid operands to a binary operator",
        "The operand types do not fit the operator (for example `struct` operands to `+`, or `%` on `float`).";
    E1005: "invalid operand to a unary operator",
        "The operand type does not fit the operator (for example `-` on a struct or `*` on a non-pointer).";
    E1006: "expression is not assignable",
        "The left side of an assignment, or the operand of `++`/`--`/`&`, is not an lvalue.";
    E1007: "assignment to a const object",
        "The object is declared `const`, or is reached through a pointer to `const`.";
    E1008: "wrong number of arguments",
        "A function is called with a different number of arguments than it declares.";
    E1009: "called object is not a function",
        "Only functions, intrinsics and pointers to functions can be called (`f(x)`, `fp(x)`, `(*fp)(x)`, `table[i](x)`, `m->shade(h)`).";
    E1010: "no such struct member",
        "The struct or union type has no member with that name.";
    E1011: "member access on a non-struct",
        "`.` needs a struct or union on the left and `->` a pointer to one.";
    E1012: "invalid subscript",
        "Only arrays and pointers can be subscripted, and the index must be an integer.";
    E1013: "incomplete type",
        "An object of type `void`, of a struct or union that is declared but not defined, or of an array without a size that nothing completes; arithmetic on `void *` or on a pointer to a function; dereferencing `void *`.";
    E1014: "not an integer constant expression",
        "Array sizes, `case` labels and enumerator values need integer values known at compile time; an expression that reads a variable or calls a function is not constant (C99 6.6). Enumerators are constants.";
    E1015: "invalid array size",
        "Array sizes must be positive integer constants.";
    E1016: "misplaced `break` or `continue`",
        "`break` must be inside a loop or `switch`, `continue` inside a loop.";
    E1017: "misplaced or duplicate `case`",
        "`case` and `default` must be inside a `switch`; each value and `default` may appear once per switch.";
    E1018: "wrong `return`",
        "A `void` function returns a value, or a non-void function has a `return` without one.";
    E1019: "invalid cast",
        "The cast converts between types C does not allow (struct to scalar, float to pointer, ...).";
    E1020: "invalid type specifiers",
        "The declaration has no type, two types, or an impossible combination such as `unsigned float`.";
    E1021: "invalid initializer",
        "Too many initialisers, braces around a scalar in the wrong place, or a non-constant initialiser for a global.";
    E1022: "call of an undeclared function",
        "C99 has no implicit function declarations. Declare the function first, or `#include \"trax.h\"` for the intrinsics.";
    E1023: "wrong declaration of an intrinsic",
        "The name belongs to a TRaX intrinsic but the declaration does not match its prototype in trax.h, or the program tries to define it.";
    E1024: "invalid constant arithmetic",
        "Division by zero or a shift out of range in a constant expression.";
    E1025: "array index out of bounds",
        "A constant index is negative or past the end of the array.";
    E1026: "invalid `sizeof`",
        "`sizeof` of a function, of `void`, of an incomplete struct or union, or of an array whose size is not known (`extern int t[];`).";
    E1027: "invalid function declaration",
        "A function returns an array or a function, a parameter has no name in a definition, a parameter is `void` when others exist, a definition takes its function type from a typedef (C99 6.9.1: it needs its own parameter list), or a function that is used is never defined.";
    E1028: "invalid struct definition",
        "A struct or union has a duplicate member, a member of incomplete type or of function type (a pointer to a function is fine), no members, or contains itself.";
    E1029: "conflicting typedef",
        "A typedef name is defined again in the same scope as a different type. Repeating a typedef with the same type is allowed (C11; W0009); an inner scope may define the name afresh.";
    E1030: "enumerator value out of range",
        "Enumerators are `int` constants (C99 6.7.2.2): an explicit value, or the previous enumerator plus one, must lie in -2147483648..2147483647.";
    E1031: "invalid enum",
        "`enum tag` names no enum defined so far (C has no forward declarations of enums: define the enumerators first), or an enum has no enumerators.";
    E1032: "invalid `printf` format",
        "The format of `printf` must be a string literal, and traxcc checks it at compile time. Supported: flags `-0+ `, a decimal width, a precision with `%f` only, the conversions `%d %i %u %x %X %c %s %f %%`, and `l` for a `long` (`%ld %lu %lx`; `%lf` is `%f`). Refused: `h`, `hh` and `ll` (`char` and `short` arguments are promoted to `int`; there is no `long long`), `*` widths, the `#` flag, flags other than `-` and precisions on `%c` and `%s`, and conversions traxsim does not implement (`%e %g %p %n` ...).";
    E1033: "wrong number of `printf` arguments",
        "Every conversion of the format except `%%` consumes one argument, and every argument after the format needs a conversion. C leaves both mistakes undefined; traxcc rejects them.";
    E1034: "`printf` argument does not match its conversion",
        "`%d %i %u %x %X %c` take an `int`, `unsigned`, `_Bool`, `char`, `short` or enum value (promoted to `int`); `%ld %lu %lx` a `long` or `unsigned long` (and not an `int`: a host `long` has 64 bits); `%s` a pointer to `char`; `%f` a `float` (promoted to `double`, as C's variadic arguments are). A mismatch prints garbage in C; traxcc rejects it. Convert the argument with a cast, or use the other conversion.";
    E1035: "invalid designator",
        "A designator does not fit the object it designates into: `.name` inside the initialiser of an array or a scalar, `[index]` inside that of a struct or a scalar, or a designator going deeper than a scalar member (`.x.y` with `x` an `int`). Designators name a member of a struct (`.x =`, `.org.x =`) or an element of an array (`[2] =`).";
    E1036: "array designator out of range",
        "The index of an array designator (`[i] =`) must be an integer constant expression from 0 to the array's size minus one. For `T a[] = {...}` the largest index decides the size.";
    E1037: "initializer overrides part of a whole-struct initializer",
        "A member was initialised with an expression of struct type (`.org = v`), and a later designator initialises only part of it (`.org.x = 1`). C99 does not say whether the rest of `.org` keeps `v`'s values, and compilers differ, so traxcc refuses it. Designate each member, or initialise the struct once. Overriding a whole member, or a scalar, is fine: the later initialiser wins.";
    E1038: "object declared `extern` but never defined",
        "An object declared with `extern` (at file scope or in a block) is used, but the kernel never defines it. A kernel is one translation unit: define the object at file scope, with or without an initialiser (`int counter;` is a definition). An `extern` declaration may come before or after the definition, and may leave an array's size to it (`extern const float table[];`).";
    // ---- kernel restrictions ----
    E2001: "type not supported on TRaX",
        "TRaX has single-precision floating point only: `double`, `long double` (and their constants, `1.0L`) and `_Complex` are rejected. Use `float` (and a struct of two floats for complex numbers).";
    E2002: "language feature not supported",
        "Not part of the kernel language: `goto` and labels, variadic function definitions and calls (a variadic prototype may be declared; `printf` is a builtin), variable-length arrays, function declarations inside functions, taking an intrinsic's address.";
    E2003: "missing or wrong entry point",
        "A kernel must define `void trax_main(void)` (or, without one, `int main(void)`).";
    E2004: "intrinsic argument must be a constant",
        "Some intrinsics take an immediate operand (`trax_getid(1..3)`).";
    E2005: "object too large for local memory",
        "Each TRaX thread has 32 KiB of local memory for its stack and globals; the object does not fit.";
    E2006: "`long long` is not supported",
        "TRaX integers are 32 bits and traxcc has no 64-bit arithmetic, so `long long`, `unsigned long long` and `ll` constants (`10LL`, `%lld`) are refused. `long` is 32 bits, as on every ILP32 target such as MIPS o32; use `long`, `int`, or `float` for large magnitudes.";
    // ---- warnings ----
    W0001: "unused variable",
        "A local variable is declared but never used.";
    W0002: "variable set but not used",
        "A local variable is assigned but its value is never read.";
    W0003: "implicit conversion loses precision",
        "A `float` is implicitly converted to an integer type (assignment, initialisation, argument or return). Write a cast if it is intended.";
    W0004: "control reaches end of non-void function",
        "A path through the function ends without `return`; the caller then reads an unspecified value (traxcc returns 0).";
    W0005: "unknown pragma",
        "Only `#pragma once` means something to traxcc; other pragmas are ignored.";
    W0006: "macro redefined",
        "A macro is defined again with a different body; the new definition wins.";
    W0007: "#warning directive",
        "The source asked for a warning with `#warning`.";
    W0008: "implicit conversion changes a constant",
        "A constant is implicitly converted to a type that cannot represent it.";
    W0009: "typedef redefined",
        "A typedef name is defined again in the same scope with the same type. C11 allows this and traxcc accepts it, but C99 does not: `gcc -std=c99 -pedantic-errors` rejects the host build. Remove the repetition (an include guard usually does).";
    W0010: "variable used uninitialised",
        "A local variable declared without an initial value is read before any value is stored in it: on every path (\"is used uninitialised\") or on some (\"may be used uninitialised\"), as gcc's `-Wall` reports. Its value there is indeterminate (C99 6.7.8): traxcc may give 0 or what the register or stack slot held, and the host build something else. Parameters, initialised declarations and locals whose address is taken are not checked, and a store to one member or element counts as a store to the whole variable.";
}

/// The title and explanation of a code given as text (`E1001`), for `--explain`.
pub fn lookup(code: &str) -> Option<(Code, &'static str, &'static str)> {
    ALL.iter()
        .copied()
        .find(|(c, _, _)| c.0.eq_ignore_ascii_case(code))
}
