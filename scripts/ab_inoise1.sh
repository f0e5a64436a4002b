#!/usr/bin/env bash
# Times Perlin::inoise1 of this tree against another revision's, the calls alternating in one
# process (benches/ab_inoise1/main.rs), for each width given (in cells; default 0.6).
#   scripts/ab_inoise1.sh <revision> [width ...]
# The revision is checked out into a temporary worktree, its inoise-core renamed to a version
# of its own so both builds link into the one binary.
set -euo pipefail
if [[ ${1:-} == -h || ${1:-} == --help || $# -lt 1 ]]; then
  sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'
  [[ $# -lt 1 ]] && exit 2
  exit 0
fi
here=$(cd "$(dirname "$0")/.." && pwd)
rev=$1
shift
work=$(mktemp -d)
trap 'git -C "$here" worktree remove --force "$work/old" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
git -C "$here" worktree add -q --detach "$work/old" "$rev"
core=$work/old/crates/inoise-core/Cargo.toml
sed -i 's/^version\.workspace = true/version = "0.0.99"/; 0,/^version = "0\.1\.0"/s//version = "0.0.99"/' "$core"
mkdir -p "$work/ab/src"
cp "$here/benches/ab_inoise1/main.rs" "$work/ab/src/main.rs"
cat > "$work/ab/Cargo.toml" <<TOML
[package]
name = "ab-inoise1"
version = "0.0.0"
edition = "2021"
publish = false
[dependencies]
old = { package = "inoise-core", path = "$work/old/crates/inoise-core" }
new = { package = "inoise-core", path = "$here/crates/inoise-core" }
fastrand = "2"
[workspace]
TOML
cargo build -q --release --manifest-path "$work/ab/Cargo.toml" --target-dir "$here/target/ab-inoise1"
for width in "${@:-0.6}"; do
  "$here/target/ab-inoise1/release/ab-inoise1" "$width"
done
