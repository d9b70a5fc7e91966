//! simtrax's CACTI tables (`--dcacheparams`, `--icacheparams`): one cache shape per line,
//! `capacity_bytes banks line_bytes area_mm2 energy_nJ`, looked up by the first three.
//!
//! The tables are simtrax's (`samples/configs/`) and are not shipped here. Without a file,
//! traxsim looks where simtrax does (`../samples/configs/` from the working directory) and
//! then in a few built-in entries: the shapes of simtrax's shipped configs (default, tiny and
//! bigcache) and of its sample script (1 and 16 icache banks). Any other shape needs the file;
//! without it the part counts as 0 with a warning, as in simtrax.

use std::path::{Path, PathBuf};

/// One table row's key: capacity in bytes, banks, line size in bytes.
pub type Shape = (u32, u32, u32);

/// One row: area in mm² and energy in nJ per access, as simtrax reads them (f32).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Entry {
    /// Area of one cache, mm².
    pub area_mm2: f32,
    /// Energy per access, nJ.
    pub energy_nj: f32,
}

/// A table and where it came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// A path, or `built-in entries`.
    pub source: String,
    /// Rows in file order (the first match wins, as in simtrax).
    pub rows: Vec<(Shape, Entry)>,
}

/// The built-in data-cache rows (from simtrax's dcacheparams.txt): the L1 and L2 of
/// default.config and tiny.config (32 KiB x 4 banks, 512 KiB x 8 banks) and of
/// bigcache.config (128 KiB x 16, 512 KiB x 16), all with 64-byte lines.
const BUILTIN_DCACHE: [(Shape, Entry); 4] = [
    ((32768, 4, 64), Entry { area_mm2: 0.391508, energy_nj: 0.165190 }),
    ((524288, 8, 64), Entry { area_mm2: 4.575878, energy_nj: 0.559878 }),
    ((131072, 16, 64), Entry { area_mm2: 2.317749, energy_nj: 0.364071 }),
    ((524288, 16, 64), Entry { area_mm2: 5.960245, energy_nj: 0.611974 }),
];

/// The built-in instruction-cache rows (from simtrax's icacheparams.txt): 4 KiB with 1 bank
/// (the default) and 16 banks (simtrax's sample script).
const BUILTIN_ICACHE: [(Shape, Entry); 2] = [
    ((4096, 1, 4), Entry { area_mm2: 0.090296, energy_nj: 0.013130 }),
    ((4096, 16, 4), Entry { area_mm2: 0.130596, energy_nj: 0.013490 }),
];

impl Table {
    /// The built-in data-cache entries.
    pub fn builtin_dcache() -> Table {
        Table { source: "built-in entries".into(), rows: BUILTIN_DCACHE.to_vec() }
    }
    /// The built-in instruction-cache entries.
    pub fn builtin_icache() -> Table {
        Table { source: "built-in entries".into(), rows: BUILTIN_ICACHE.to_vec() }
    }

    /// Parse table text. Lines whose first field is not a number (simtrax's header) are
    /// skipped, as simtrax does; a line that starts with a number must have all five.
    pub fn parse(source: &str, text: &str) -> Result<Table, String> {
        let mut rows = Vec::new();
        for (i, line) in text.lines().enumerate() {
            let fields: Vec<&str> = line.split_whitespace().collect();
            let Some(first) = fields.first() else { continue };
            if first.parse::<u32>().is_err() {
                continue;
            }
            let bad = |what: &str| format!("{source}:{}: expected `capacity_bytes banks line_bytes area_mm2 energy_nJ`, {what}", i + 1);
            if fields.len() != 5 {
                return Err(bad(&format!("found {} fields", fields.len())));
            }
            let int = |k: usize| fields[k].parse::<u32>().map_err(|_| bad(&format!("found `{}`", fields[k])));
            let num = |k: usize| match fields[k].parse::<f32>() {
                Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
                _ => Err(bad(&format!("found `{}`", fields[k]))),
            };
            rows.push(((int(0)?, int(1)?, int(2)?), Entry { area_mm2: num(3)?, energy_nj: num(4)? }));
        }
        Ok(Table { source: source.into(), rows })
    }

    /// Read a table file.
    pub fn load(path: &Path) -> Result<Table, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read `{}`: {e}", path.display()))?;
        Table::parse(&path.display().to_string(), &text)
    }

    /// The first row for `shape`.
    pub fn lookup(&self, shape: Shape) -> Option<Entry> {
        self.rows.iter().find(|(s, _)| *s == shape).map(|(_, e)| *e)
    }

    /// The table a run uses: `explicit` if given, else simtrax's default location relative
    /// to the working directory (`../samples/configs/NAME`) if it exists, else the built-in
    /// entries.
    pub fn resolve(explicit: Option<&Path>, name: &str, builtin: fn() -> Table) -> Result<Table, String> {
        if let Some(p) = explicit {
            return Table::load(p);
        }
        let simtrax_default = PathBuf::from("../samples/configs").join(name);
        if simtrax_default.is_file() {
            return Table::load(&simtrax_default);
        }
        Ok(builtin())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_simtrax_format_and_takes_the_first_match() {
        let text = "Cache size (bytes)\tNum banks\tLine Size (bytes)\tArea (mm2)\tEnergy (nJ)\n\
                    1024  1\t   32\t\t0.045308\t0.057741\n\n\
                    1024  1\t   32\t\t9\t9\n\
                    32768\t   4\t\t64\t\t0.5\t0.25\n";
        let t = Table::parse("t.txt", text).unwrap();
        assert_eq!(t.lookup((1024, 1, 32)), Some(Entry { area_mm2: 0.045308, energy_nj: 0.057741 }));
        assert_eq!(t.lookup((32768, 4, 64)), Some(Entry { area_mm2: 0.5, energy_nj: 0.25 }));
        assert_eq!(t.lookup((32768, 4, 32)), None);
        let e = Table::parse("t.txt", "x\n1024 1 32 0.1\n").unwrap_err();
        assert_eq!(e, "t.txt:2: expected `capacity_bytes banks line_bytes area_mm2 energy_nJ`, found 4 fields");
        assert!(Table::parse("t.txt", "1024 1 32 0.1 -3\n").unwrap_err().contains("found `-3`"));
    }

    #[test]
    fn builtin_entries_cover_the_shipped_configs() {
        let d = Table::builtin_dcache();
        assert_eq!(d.lookup((32768, 4, 64)).unwrap().area_mm2, 0.391508);
        assert_eq!(d.lookup((524288, 8, 64)).unwrap().energy_nj, 0.559878);
        assert!(Table::builtin_icache().lookup((4096, 16, 4)).is_some());
    }
}
