//! Where inlined code came from: the table behind the `#@inline` and `#@in` records of the
//! assembly (docs/assembler.md, "Inlined calls"), so a fault inside an inlined helper is
//! reported with the chain of calls down to the kernel's own line, as DWARF's inlined
//! subroutines allow.
//!
//! A CLIF source location is a position plus one (`lower/expr.rs`): a real position (below
//! `source::VIRT_BASE`) or a virtual one (a macro-expanded token, `VIRT_BASE` plus at most a few
//! million). An instruction that came from an inlined body gets a *tagged* location instead:
//! [`TAG`] plus an index into [`InlineSites::locs`], which holds the location it had in the
//! callee and the inline site it is in; the tags lie above every position the preprocessor
//! can make. A site is the callee's name and the location of the call it replaced, which is
//! itself plain or tagged (a call inside a body that was inlined in turn). Cranelift's passes
//! carry locations through untouched; only the asm printer looks inside.

use std::collections::HashMap;
use std::rc::Rc;

/// The first tagged location (virtual positions stay far below it: the preprocessor stops
/// after 2^20 expanded tokens).
pub const TAG: u32 = 0xC000_0000;
/// One past the last tagged location (`u32::MAX` is Cranelift's "no location").
const TAG_END: u32 = u32::MAX;

/// Whether `loc` is a tagged location.
pub fn is_tagged(loc: u32) -> bool {
    (TAG..TAG_END).contains(&loc)
}

/// An inline site: `callee`'s body inlined in place of the call at `call` (a location).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Site {
    /// The inlined function.
    pub callee: Rc<str>,
    /// The call's location (plain or tagged).
    pub call: u32,
}

/// Every inline site and tagged location of a module.
#[derive(Clone, Debug, Default)]
pub struct InlineSites {
    /// Sites; a tagged location's site is an index here.
    pub sites: Vec<Site>,
    /// Tagged locations: (plain location, site index).
    pub locs: Vec<(u32, u32)>,
    site_ids: HashMap<Site, u32>,
    loc_ids: HashMap<(u32, u32), u32>,
}

impl InlineSites {
    /// The plain location and, for a tagged one, its site.
    pub fn resolve(&self, loc: u32) -> (u32, Option<u32>) {
        if !is_tagged(loc) {
            return (loc, None);
        }
        match self.locs.get((loc - TAG) as usize) {
            Some(&(plain, site)) => (plain, Some(site)),
            None => (0, None),
        }
    }

    fn site(&mut self, callee: &Rc<str>, call: u32) -> u32 {
        let s = Site { callee: callee.clone(), call };
        if let Some(&id) = self.site_ids.get(&s) {
            return id;
        }
        let id = self.sites.len() as u32;
        self.sites.push(s.clone());
        self.site_ids.insert(s, id);
        id
    }

    fn tagged(&mut self, plain: u32, site: u32) -> u32 {
        let next = self.locs.len() as u32;
        let id = *self.loc_ids.entry((plain, site)).or_insert(next);
        if id == next {
            if TAG as u64 + next as u64 >= TAG_END as u64 {
                crate::ice!("inline", "more than 2^30 distinct inlined source locations");
            }
            self.locs.push((plain, site));
        }
        TAG + id
    }

    /// The location, in the caller, of an instruction at `loc` in `callee`'s body when that
    /// body replaces the call at `call`. An instruction without a location keeps none.
    pub fn rebase(&mut self, loc: u32, callee: &Rc<str>, call: u32) -> u32 {
        self.rebase_memo(loc, callee, call, &mut HashMap::new())
    }

    /// [`rebase`](Self::rebase) for a whole body inlined at one call: `memo` holds the
    /// locations already rebased for this `callee` and `call` (a body repeats its locations,
    /// and every instruction of a nested site used to walk the same chain of sites again,
    /// 14 % of compiling kernels/pathtracer.c). Sites and tags are created in the same order
    /// as without it.
    pub fn rebase_memo(&mut self, loc: u32, callee: &Rc<str>, call: u32, memo: &mut HashMap<u32, u32>) -> u32 {
        if loc == 0 {
            return 0;
        }
        if let Some(&r) = memo.get(&loc) {
            return r;
        }
        let (plain, inner) = self.resolve(loc);
        let site = match inner {
            // the callee's own code: directly in the new site
            None => self.site(callee, call),
            // code the callee had inlined itself: its site's call moves into the caller too
            Some(s) => {
                let Site { callee: inner_callee, call: inner_call } = self.sites[s as usize].clone();
                let moved = self.rebase_memo(inner_call, callee, call, memo);
                self.site(&inner_callee, moved)
            }
        };
        let r = self.tagged(plain, site);
        memo.insert(loc, r);
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nested_inlining_keeps_the_whole_chain() {
        let mut t = InlineSites::default();
        let (leaf, mid): (Rc<str>, Rc<str>) = ("leaf".into(), "mid".into());
        // `leaf` (its code at 100) inlined into `mid` at the call at 200
        let in_mid = t.rebase(100, &leaf, 200);
        assert!(is_tagged(in_mid));
        // then `mid` inlined into `main` at 300: the leaf's code is at 100, in site
        // leaf-at-(200 in site mid-at-300)
        let in_main = t.rebase(in_mid, &mid, 300);
        let (plain, site) = t.resolve(in_main);
        assert_eq!(plain, 100);
        let s = &t.sites[site.unwrap() as usize];
        assert_eq!(&*s.callee, "leaf");
        let (call_plain, call_site) = t.resolve(s.call);
        assert_eq!(call_plain, 200);
        let outer = &t.sites[call_site.unwrap() as usize];
        assert_eq!((&*outer.callee, outer.call), ("mid", 300));
        // mid's own code inlined at 300 shares that outer site
        let own = t.rebase(250, &mid, 300);
        assert_eq!(t.resolve(own).1, call_site);
        assert_eq!(t.rebase(0, &mid, 300), 0);
        assert_eq!(t.resolve(42), (42, None));
        // a macro-expanded token's location is plain
        assert_eq!(t.resolve(0x8000_0042), (0x8000_0042, None));
    }
}
