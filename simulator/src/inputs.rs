//! What produced a run, for `--stats-json` and sweep rows: the traxsim build, the command
//! line, every input file with its SHA-256, the image and chip shape, the config's text and
//! every modelling flag. A folder of results can then be tabulated without the command lines,
//! and two results can be told apart (or found equal) by their inputs alone.

use crate::cli::{Args, LayoutArg};
use schemars::JsonSchema;
use serde::Serialize;
use sha2::{Digest, Sha256};
use std::io::Read;
use std::path::Path;

/// The version of the `--stats-json` document's shape ([`crate::report::Report`]): raised on
/// any change that can break a reader (a field removed, renamed or changing meaning); new
/// fields are added without raising it. docs/stats-json.schema.json is the schema.
pub const SCHEMA_VERSION: u32 = 1;

/// traxsim's version, with the git commit it was built from (when built from a checkout).
pub fn traxsim_version() -> String {
    match option_env!("TRAXSIM_GIT_COMMIT") {
        Some(c) if !c.is_empty() => format!("{} ({c})", env!("CARGO_PKG_VERSION")),
        _ => env!("CARGO_PKG_VERSION").to_string(),
    }
}

/// A file the run read: its path as given, its size and its SHA-256.
#[derive(Clone, Debug, Serialize, JsonSchema)]
pub struct FileDigest {
    /// The path as given on the command line (or, for a material library, as the OBJ names it,
    /// relative to the OBJ's folder).
    pub path: String,
    /// Size in bytes.
    pub bytes: u64,
    /// SHA-256 of the contents, 64 lowercase hex digits.
    pub sha256: String,
}

impl FileDigest {
    /// Read and hash `path` (streamed: a 500 MB OBJ is not held twice).
    pub fn of(path: &Path) -> Result<FileDigest, String> {
        let mut f = std::fs::File::open(path).map_err(|e| format!("cannot read `{}`: {e}", path.display()))?;
        let mut h = Sha256::new();
        let mut buf = vec![0u8; 1 << 16];
        let mut bytes = 0u64;
        loop {
            let n = f.read(&mut buf).map_err(|e| format!("cannot read `{}`: {e}", path.display()))?;
            if n == 0 {
                break;
            }
            h.update(&buf[..n]);
            bytes += n as u64;
        }
        Ok(FileDigest { path: path.display().to_string(), bytes, sha256: hex(&h.finalize()) })
    }
}

/// SHA-256 of `data` as 64 lowercase hex digits.
pub fn sha256_hex(data: &[u8]) -> String {
    hex(&Sha256::digest(data))
}

fn hex(b: &[u8]) -> String {
    b.iter().map(|x| format!("{x:02x}")).collect()
}

/// The scene.
#[derive(Clone, Debug, Serialize, JsonSchema)]
pub struct SceneInputs {
    /// `model` (an OBJ), `builtin-cornell` (no `--model`), `none` (`--no-scene`) or
    /// `mem-file` (`--load-mem-file`).
    pub source: String,
    /// The OBJ (`--model`).
    pub model: Option<FileDigest>,
    /// The material libraries the OBJ names (`mtllib`) that exist.
    pub materials: Vec<FileDigest>,
    /// `--view-file`.
    pub view_file: Option<FileDigest>,
    /// `--light-file`.
    pub light_file: Option<FileDigest>,
    /// `--load-mem-file`'s memory image.
    pub mem_file: Option<FileDigest>,
    /// `compact` or `simtrax` (`--layout`).
    pub layout: String,
    /// `--max-leaf-size`.
    pub max_leaf_size: u32,
    /// `--epsilon` (header word 18).
    pub epsilon: f32,
    /// `--far-value` (camera word 33).
    pub far_value: f32,
    /// `--background` r g b.
    pub background: [f32; 3],
    /// `--heap-words`.
    pub heap_words: u32,
}

/// The image.
#[derive(Clone, Debug, Serialize, JsonSchema)]
pub struct ImageInputs {
    /// `--width`.
    pub width: u32,
    /// `--height`.
    pub height: u32,
    /// `--num-samples` (header word 17).
    pub samples: u32,
    /// `--ray-depth` (header word 16).
    pub ray_depth: u32,
    /// `--rays-per-pixel` (for rays per second).
    pub rays_per_pixel: u32,
}

/// The chip's shape.
#[derive(Clone, Debug, Serialize, JsonSchema)]
pub struct ChipInputs {
    /// `--num-TMs`: TMs per L2.
    pub tms_per_l2: u32,
    /// `--num-thread-procs`: threads per TM.
    pub threads_per_tm: u32,
    /// `--num-l2s`.
    pub l2s: u32,
    /// `--num-regs`.
    pub num_regs: usize,
    /// `--num-globals`.
    pub num_globals: usize,
    /// `--num-icaches` per TM.
    pub icaches: u32,
    /// `--num-icache-banks` per icache.
    pub icache_banks: u32,
    /// `--clock-mhz`.
    pub clock_mhz: f64,
}

/// The config file (`--config-file`, or the built-in default).
#[derive(Clone, Debug, Serialize, JsonSchema)]
pub struct ConfigInputs {
    /// The path, or `built-in default.config`.
    pub source: String,
    /// SHA-256 of the text.
    pub sha256: String,
    /// The text, as read.
    pub contents: String,
}

/// The flags that change what is modelled or how the run ends.
#[derive(Clone, Debug, Serialize, JsonSchema)]
pub struct ModellingInputs {
    /// `--functional`: the untimed model.
    pub functional: bool,
    /// `--disable-usimm`: fixed-latency DRAM instead of the banked model.
    pub disable_usimm: bool,
    /// `--approx-rcp-rsqrt`.
    pub approx_rcp_rsqrt: bool,
    /// `--stop-cycle`.
    pub stop_cycle: Option<u64>,
    /// `--max-instructions` per thread.
    pub max_instructions: u64,
    /// `--ignore-dcache-area`.
    pub ignore_dcache_area: bool,
    /// `--dcacheparams` as read (null: simtrax's default path or the built-in entries).
    pub dcacheparams: Option<FileDigest>,
    /// `--icacheparams` as read.
    pub icacheparams: Option<FileDigest>,
    /// `--sim-threads` as asked (0: automatic); the results do not depend on it.
    pub sim_threads: usize,
    /// simtrax options given that have no effect here (the warnings printed for them).
    pub ignored_simtrax_options: Vec<String>,
}

/// Everything the run's results depend on.
#[derive(Clone, Debug, Serialize, JsonSchema)]
pub struct Inputs {
    /// The process's arguments, the program name first.
    pub command_line: Vec<String>,
    /// The working directory the relative paths are relative to.
    pub working_directory: String,
    /// The kernel's assembly file (null with `--bench`-like runs that have none).
    pub kernel: Option<FileDigest>,
    /// The scene.
    pub scene: SceneInputs,
    /// The image.
    pub image: ImageInputs,
    /// The chip.
    pub chip: ChipInputs,
    /// The config.
    pub config: ConfigInputs,
    /// The modelling flags.
    pub modelling: ModellingInputs,
}

/// The material libraries an OBJ names, relative to its folder, that exist.
fn material_libraries(obj: &Path) -> Vec<std::path::PathBuf> {
    let Ok(f) = std::fs::File::open(obj) else { return vec![] };
    let dir = obj.parent().unwrap_or(Path::new(""));
    let mut libs = Vec::new();
    use std::io::BufRead;
    for line in std::io::BufReader::new(f).lines().map_while(Result::ok) {
        if let Some(rest) = line.trim_start().strip_prefix("mtllib") {
            if rest.starts_with(char::is_whitespace) {
                for name in rest.split_whitespace() {
                    let p = dir.join(name);
                    if p.is_file() && !libs.contains(&p) {
                        libs.push(p);
                    }
                }
            }
        }
    }
    libs
}

fn digest(p: &Option<std::path::PathBuf>) -> Result<Option<FileDigest>, String> {
    p.as_deref().map(FileDigest::of).transpose()
}

impl Inputs {
    /// The inputs of a run with `args` (as parsed from `command_line`), kernel `kernel` and
    /// config `config_text` (`None`: the built-in default). Reads and hashes every input file.
    pub fn describe(args: &Args, command_line: Vec<String>, kernel: Option<&Path>, config_source: &str, config_text: &str) -> Result<Inputs, String> {
        let shape = args.chip_shape()?;
        let model = digest(&args.model)?;
        let materials = match &args.model {
            Some(m) => material_libraries(m).iter().map(|p| FileDigest::of(p)).collect::<Result<_, _>>()?,
            None => vec![],
        };
        let source = if args.compat.load_mem_file {
            "mem-file"
        } else if args.no_scene {
            "none"
        } else if args.model.is_some() {
            "model"
        } else {
            "builtin-cornell"
        };
        Ok(Inputs {
            command_line,
            working_directory: std::env::current_dir().map(|d| d.display().to_string()).unwrap_or_default(),
            kernel: kernel.map(FileDigest::of).transpose()?,
            scene: SceneInputs {
                source: source.into(),
                model,
                materials,
                view_file: digest(&args.view_file)?,
                light_file: digest(&args.light_file)?,
                mem_file: if args.compat.load_mem_file { Some(FileDigest::of(&args.mem_file)?) } else { None },
                layout: match args.layout {
                    LayoutArg::Compact => "compact",
                    LayoutArg::Simtrax => "simtrax",
                }
                .into(),
                max_leaf_size: args.max_leaf_size,
                epsilon: args.epsilon,
                far_value: args.far_value,
                background: [args.background[0], args.background[1], args.background[2]],
                heap_words: args.heap_words,
            },
            image: ImageInputs {
                width: args.width,
                height: args.height,
                samples: args.num_samples,
                ray_depth: args.ray_depth,
                rays_per_pixel: args.rays_per_pixel,
            },
            chip: ChipInputs {
                tms_per_l2: shape.tms_per_l2(),
                threads_per_tm: shape.threads_per_tm(),
                l2s: shape.l2s(),
                num_regs: args.num_regs,
                num_globals: args.num_globals,
                icaches: args.num_icaches,
                icache_banks: args.num_icache_banks,
                clock_mhz: args.clock_mhz,
            },
            config: ConfigInputs { source: config_source.into(), sha256: sha256_hex(config_text.as_bytes()), contents: config_text.into() },
            modelling: ModellingInputs {
                functional: args.functional,
                disable_usimm: args.disable_usimm,
                approx_rcp_rsqrt: args.approx_rcp_rsqrt,
                stop_cycle: args.stop_cycle,
                max_instructions: args.max_instructions,
                ignore_dcache_area: args.ignore_dcache_area,
                dcacheparams: digest(&args.dcacheparams)?,
                icacheparams: digest(&args.icacheparams)?,
                sim_threads: args.sim_threads,
                ignored_simtrax_options: args.compat.warnings(),
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sha256_of_known_strings() {
        // FIPS 180-2's examples
        assert_eq!(sha256_hex(b"abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
        assert_eq!(sha256_hex(b""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    }

    #[test]
    fn file_digest_streams_the_whole_file() {
        let p = std::env::temp_dir().join(format!("traxsim-inputs-{}.bin", std::process::id()));
        let data: Vec<u8> = (0..200_000u32).map(|i| (i * 7 % 251) as u8).collect();
        std::fs::write(&p, &data).unwrap();
        let d = FileDigest::of(&p).unwrap();
        assert_eq!(d.bytes, 200_000);
        assert_eq!(d.sha256, sha256_hex(&data));
        std::fs::remove_file(&p).unwrap();
    }
}
