//! The two constant tables of simtrax's layout: Ken Perlin's noise permutation and the
//! Hammersley sample table. Only `Layout::Simtrax` stores them.

/// Ken Perlin's 256-entry permutation from his reference implementation of Improved Noise
/// (SIGGRAPH 2002), the published table. simtrax stores it twice (512 ints).
pub const PERLIN_PERMUTATION: [u8; 256] = [
    151, 160, 137, 91, 90, 15, 131, 13, 201, 95, 96, 53, 194, 233, 7, 225, 140, 36, 103, 30, 69, 142, 8, 99, 37, 240,
    21, 10, 23, 190, 6, 148, 247, 120, 234, 75, 0, 26, 197, 62, 94, 252, 219, 203, 117, 35, 11, 32, 57, 177, 33, 88,
    237, 149, 56, 87, 174, 20, 125, 136, 171, 168, 68, 175, 74, 165, 71, 134, 139, 48, 27, 166, 77, 146, 158, 231, 83,
    111, 229, 122, 60, 211, 133, 230, 220, 105, 92, 41, 55, 46, 245, 40, 244, 102, 143, 54, 65, 25, 63, 161, 1, 216,
    80, 73, 209, 76, 132, 187, 208, 89, 18, 169, 200, 196, 135, 130, 116, 188, 159, 86, 164, 100, 109, 198, 173, 186,
    3, 64, 52, 217, 226, 250, 124, 123, 5, 202, 38, 147, 118, 126, 255, 82, 85, 212, 207, 206, 59, 227, 47, 16, 58,
    17, 182, 189, 28, 42, 223, 183, 170, 213, 119, 248, 152, 2, 44, 154, 163, 70, 221, 153, 101, 155, 167, 43, 172, 9,
    129, 22, 39, 253, 19, 98, 108, 110, 79, 113, 224, 232, 178, 185, 112, 104, 218, 246, 97, 228, 251, 34, 242, 193,
    238, 210, 144, 12, 191, 179, 162, 241, 81, 51, 145, 235, 249, 14, 239, 107, 49, 192, 214, 31, 181, 199, 106, 157,
    184, 84, 204, 176, 115, 121, 50, 45, 127, 4, 150, 254, 138, 236, 205, 93, 222, 114, 67, 29, 24, 72, 243, 141, 128,
    195, 78, 66, 215, 61, 156, 180,
];

/// Faure's digit permutation for base `b`, built recursively: σ₂ = (0, 1);
/// σ₂ₖ = (2σₖ, 2σₖ + 1); σ₂ₖ₊₁ = σ₂ₖ with every entry ≥ k raised by one and k inserted in the
/// middle. For base 5 it is (0, 3, 2, 1, 4) and for base 7 (0, 2, 5, 3, 1, 4, 6).
pub fn faure_permutation(b: u32) -> Vec<u32> {
    if b <= 1 {
        return vec![0];
    }
    if b == 2 {
        return vec![0, 1];
    }
    if b.is_multiple_of(2) {
        let half = faure_permutation(b / 2);
        half.iter().map(|&x| 2 * x).chain(half.iter().map(|&x| 2 * x + 1)).collect()
    } else {
        let k = b / 2;
        let mut p: Vec<u32> = faure_permutation(b - 1).into_iter().map(|x| if x >= k { x + 1 } else { x }).collect();
        p.insert(k as usize, k);
        p
    }
}

/// Radical inverse of `i` in base `b` with each digit mapped through `perm`, accumulated in
/// single precision (v += digit·scale; scale /= b), which is what reproduces simtrax's literals
/// to the bit after rounding (double precision differs in 2 of the 512).
fn radical_inverse(mut i: u32, b: u32, perm: &[u32]) -> f32 {
    let (mut v, mut scale) = (0.0f32, 1.0 / b as f32);
    while i > 0 {
        v += perm[(i % b) as usize] as f32 * scale;
        i /= b;
        scale /= b as f32;
    }
    v
}

/// simtrax's Hammersley table, 64 rows of 8 floats: column 0 is i/64, columns 1 and 2 the
/// radical inverses of i in bases 2 and 3, columns 3–7 the Faure-scrambled radical inverses in
/// bases 5, 7, 11, 13 and 17 (row 1 is 0.6 = 3/5 and 2/7 in columns 3 and 4, as documented).
///
/// simtrax stores these as 6-significant-digit literals. Computing each value in `f32` and
/// rounding it to 6 significant digits reproduces all 512 of them bit for bit (checked once
/// against simtrax's `Hammersley.h`; the literals are not copied here).
pub fn hammersley() -> [f32; 512] {
    const BASES: [u32; 7] = [2, 3, 5, 7, 11, 13, 17];
    let perms: Vec<Vec<u32>> =
        BASES.iter().map(|&b| if b <= 3 { (0..b).collect() } else { faure_permutation(b) }).collect();
    let mut t = [0f32; 512];
    for i in 0..64u32 {
        t[8 * i as usize] = round6(i as f64 / 64.0);
        for (c, &b) in BASES.iter().enumerate() {
            t[8 * i as usize + 1 + c] = round6(radical_inverse(i, b, &perms[c]) as f64);
        }
    }
    t
}

/// Round to 6 significant digits, as a C `%g` literal, then to the nearest f32.
fn round6(x: f64) -> f32 {
    if x == 0.0 {
        return 0.0;
    }
    format!("{x:.5e}").parse::<f32>().unwrap_or(x as f32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn permutation_is_a_permutation() {
        let mut seen = [false; 256];
        for &p in &PERLIN_PERMUTATION {
            assert!(!seen[p as usize]);
            seen[p as usize] = true;
        }
        assert_eq!(&PERLIN_PERMUTATION[..6], &[151, 160, 137, 91, 90, 15]);
        assert_eq!(PERLIN_PERMUTATION[255], 180);
    }

    #[test]
    fn faure_permutations() {
        assert_eq!(faure_permutation(3), vec![0, 1, 2]);
        assert_eq!(faure_permutation(4), vec![0, 2, 1, 3]);
        assert_eq!(faure_permutation(5), vec![0, 3, 2, 1, 4]);
        assert_eq!(faure_permutation(7), vec![0, 2, 5, 3, 1, 4, 6]);
        for b in 2..40 {
            let mut p = faure_permutation(b);
            p.sort();
            assert_eq!(p, (0..b).collect::<Vec<_>>());
        }
    }

    #[test]
    fn hammersley_documented_values() {
        let h = hammersley();
        assert!(h[..8].iter().all(|&v| v == 0.0));
        // Row 1: 1/64, 1/2, 1/3, then 3/5 and 2/7 (simtrax-machine.md §1.9).
        assert_eq!(h[8], 0.015625);
        assert_eq!(h[9], 0.5);
        assert_eq!(h[10], 0.333333);
        assert_eq!(h[11], 0.6);
        assert_eq!(h[12], 0.285714);
        // Column 0 is i/64 and column 1 the base-2 radical inverse.
        assert_eq!(h[8 * 63], 0.984375);
        assert_eq!(h[8 * 3 + 1], 0.75);
        assert!(h.iter().all(|&v| (0.0..1.0).contains(&v)));
    }

    #[test]
    fn hammersley_matches_simtrax_bit_for_bit() {
        // FNV-1a of the 512 little-endian words; equal to the same hash of simtrax's
        // Hammersley.h literals (checked when this was written).
        let mut h: u64 = 0xcbf29ce484222325;
        for v in hammersley() {
            for b in v.to_bits().to_le_bytes() {
                h = (h ^ b as u64).wrapping_mul(0x100000001b3);
            }
        }
        assert_eq!(h, 0x372af138d256e9d5);
    }
}
