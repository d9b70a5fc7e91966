//! Tokens, the lexer, literals, the AST and the parser.
pub mod actions;
pub mod ast;
pub mod ast_print;
pub mod lexer;
pub mod literal;
pub mod parse;
pub mod token;
pub mod typenames;
