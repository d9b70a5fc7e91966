//! `--write-dot`: the BVH as an undirected Graphviz graph, in simtrax's verbose `bvh.dot` format.
//!
//! ```text
//! graph BVH {
//! Node0 [label="0, 1, 0"];
//! Node1 [label="1, 3, 0"];
//! Node2 [label="2, 65932, 0"];
//! Node0 -- Node1;
//! Node0 -- Node2;
//! ...
//! }
//! ```
//! A label is `index, word 7, treelet id`: word 7 is the left child's index for an interior node
//! and the first triangle's address for a leaf; the treelet id is always 0 (no treelets). The root's
//! label comes first; then each interior node visited emits its two children's labels and its two
//! edges, and the walk goes on left before right. It stops at leaves and at depth `depth` (the
//! root's children are depth 1), read from the memory image as simtrax reads it.

use super::layout::{header, MemoryImage, NODE_WORDS};
use std::io::{self, Write};

/// Write the BVH of `image` to `out`, `depth` levels deep.
pub fn write_dot(image: &MemoryImage, depth: u32, out: &mut impl Write) -> io::Result<()> {
    let Some(base) = image.bvh_start() else {
        return Err(io::Error::new(io::ErrorKind::InvalidInput, "the memory image has no BVH (no scene is loaded)"));
    };
    debug_assert_eq!(image.header(header::START_SCENE), base);
    let count = image.num_nodes() as usize;
    let node = |i: usize| -> io::Result<(i32, u32)> {
        if i >= count {
            return Err(io::Error::new(io::ErrorKind::InvalidData, format!("BVH node {i} is out of range")));
        }
        let at = base as usize + NODE_WORDS * i;
        Ok((image.words[at + 6] as i32, image.words[at + 7]))
    };
    let mut w = io::BufWriter::new(out);
    writeln!(w, "graph BVH {{")?;
    writeln!(w, "Node0 [label=\"0, {}, 0\"];", node(0)?.1)?;
    // Explicit stack, right pushed first, so that the output is the recursive order without
    // recursion depth limits.
    let mut stack = vec![(0usize, 0u32)];
    while let Some((i, d)) = stack.pop() {
        if d == depth {
            continue;
        }
        let (kind, left) = node(i)?;
        if kind >= 0 {
            continue;
        }
        let l = left as usize;
        let (_, lw) = node(l)?;
        let (_, rw) = node(l + 1)?;
        writeln!(w, "Node{l} [label=\"{l}, {lw}, 0\"];")?;
        writeln!(w, "Node{} [label=\"{}, {rw}, 0\"];", l + 1, l + 1)?;
        writeln!(w, "Node{i} -- Node{l};")?;
        writeln!(w, "Node{i} -- Node{};", l + 1)?;
        stack.push((l + 1, d + 1));
        stack.push((l, d + 1));
    }
    writeln!(w, "}}")?;
    w.flush()
}
