//! The examples of `inoise`, a package of their own so that building them builds only what
//! they use: `cargo run --release --example figure1` (Figure 1 of the sketch), `bump`
//! (Figure 2: bump-mapped normals), `tile` (a tileable texture of exact texel means) and
//! `quickstart`. See the repository README. The library itself is empty.
