//! Prefix sums of one integer gradient component along the permutation: the rows that the 2D
//! and 3D box tables (`tables.rs`, `tables3.rs`) are made of, and their windows.
//!
//! The component is given per final hash value, `comp[h]`, as a small integer (twice the 2D
//! components, the 3D ones as they are), so every entry is an exact integer. Over a whole
//! period each component sums to zero (`grad.rs`), so a row needs positions `0..256` only and
//! windows wrap freely.

/// One row: `row[r]` a sum over `i < r`.
pub(crate) type Row = [i16; 256];
/// One row per inner offset `y`: 128 KiB.
pub(crate) type Rows = [Row; 256];

/// `row[r] = Σ_{i<r} comp[P[i]]`.
pub(crate) const fn fill_row(perm: &[u8; 256], comp: &[i16; 256], row: &mut Row) {
    row[0] = 0;
    let mut r = 1;
    while r < 256 {
        row[r] = row[r - 1] + comp[perm[r - 1] as usize];
        r += 1;
    }
}

/// `rows[y][r] = Σ_{i<r} comp[P[(P[i] + y) mod 256]]`, in place (`const` for the reference
/// tables; on the heap otherwise, so the 128 KiB never pass through a stack).
pub(crate) const fn fill_rows(perm: &[u8; 256], comp: &[i16; 256], rows: &mut Rows) {
    let mut y = 0;
    while y < 256 {
        #[allow(clippy::cast_possible_truncation)] // y < 256
        fill_row_at(perm, comp, y as u8, &mut rows[y]);
        y += 1;
    }
}

/// Row `y` of [`fill_rows`]: `row[r] = Σ_{i<r} comp[P[(P[i] + y) mod 256]]`.
pub(crate) const fn fill_row_at(perm: &[u8; 256], comp: &[i16; 256], y: u8, row: &mut Row) {
    row[0] = 0;
    let mut r = 1;
    while r < 256 {
        let h = perm[(perm[r - 1] as usize + y as usize) & 255];
        row[r] = row[r - 1] + comp[h as usize];
        r += 1;
    }
}

/// The sum over the `len` entries from `start`, cyclic: `row[start + len] − row[start]`.
#[inline(always)]
pub(crate) fn window(row: &Row, start: u8, len: u8) -> i16 {
    row[usize::from(start.wrapping_add(len))] - row[usize::from(start)]
}
