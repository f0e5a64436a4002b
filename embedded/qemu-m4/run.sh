#!/usr/bin/env bash
# Runs src/main.rs on a Cortex-M4F under QEMU (mps2-an386, semihosting) and on the host, and
# fails unless every call gives the same bits on both, the run finished, and every call's
# stack high-water mark is within its bound. Prints each call's stack and instructions.
# Needs the thumbv7em-none-eabihf target and qemu-system-arm (.ci/run installs both).
set -euo pipefail
cd "$(dirname "$0")"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
status=0
# Without the tables (the table-free paths) and with them (the tabled paths); INOISE_M4_CONFIGS
# picks some (`plain`, `tables`).
for config in ${INOISE_M4_CONFIGS:-plain tables}; do
  features=${config#plain}
  dir=target/${features:-plain}
  echo "-- ${features:-no} features"
  if ! timeout 900 cargo run -q --release --target thumbv7em-none-eabihf --target-dir "$dir" \
    --features "$features" --bin inoise-qemu-m4 >"$out/m4.txt"; then
    echo "FAILED: the Cortex-M4 run (a panic, a fault or the 900 s timeout); its last lines:"
    tail -n 20 "$out/m4.txt"
    status=1
    continue
  fi
  cargo run -q --release --target-dir "$dir" --features "$features" --bin inoise-qemu-m4 >"$out/host.txt"
  # Every case in the source, counted apart from the runs, so a dropped case fails too.
  cases=$(grep -c 'p\.case(' src/cases.rs)
  python3 - "$out/m4.txt" "$out/host.txt" "$cases" <<'PY' || status=1
import sys
# Stack bound per case family (the name before the slash): 4 KiB unless listed. Footprints
# and their filters hold up to 64 probes, the texel grids a tile of sums, and the grids'
# cases their output too (docs/EMBEDDED.md).
BOUND = 4096
OWN = {
    "inoise2_footprint": 12288, "ifbm2_footprint": 12288, "inoise3_footprint": 12288,
    "ifbm3_footprint": 12288, "turbulence": 12288,
    "turbulence_stats": 12288, "lambert": 12288,
    "inoise2_grid": 16384, "ifbm2_grid": 16384, "inoise3_grid": 16384,
}
m4 = open(sys.argv[1]).read().splitlines()
host = open(sys.argv[2]).read().splitlines()
if "done" not in m4:
    sys.exit("the Cortex-M4 run did not finish:\n" + "\n".join(m4[-5:]))
bits = lambda lines: [l for l in lines if l.startswith("bits ")]
a, b = bits(m4), bits(host)
failed = False
if len(b) != int(sys.argv[3]):
    failed = True
    print(f"MISSING CASES: the host ran {len(b)} of the {sys.argv[3]} in src/cases.rs")
if a != b:
    failed = True
    for x, y in zip(a, b):
        if x != y:
            print(f"DIFFERENT BITS\n  cortex-m4: {x}\n  host:      {y}")
    if len(a) != len(b):
        print(f"DIFFERENT CASES: {len(a)} on the Cortex-M4, {len(b)} on the host")
else:
    print(f"the same bits on the Cortex-M4 and the host: {len(a) - 1} calls and the empty probe")
stack = {l.split()[1]: int(l.split()[2]) for l in m4 if l.startswith("stack ")}
insns = {l.split()[1]: int(l.split()[2]) for l in m4 if l.startswith("instructions ")}
cal = next(int(l.split()[2]) for l in m4 if l.startswith("calibration "))
if abs(cal - 1000) > 8:
    failed = True
    print(f"instruction count off scale: 1000 nops counted as {cal}")
base_s, base_i = stack.pop("empty/none"), insns.pop("empty/none")
print(f"{'call':<26} {'stack B':>8} {'bound':>6} {'instructions':>13}   (the probe's own {base_s} B, {base_i} instructions taken off)")
for name, used in stack.items():
    used -= base_s
    limit = OWN.get(name, OWN.get(name.split("/")[0], BOUND))
    over = used > limit
    failed |= over
    print(f"{name:<26} {used:>8} {limit:>6} {insns[name] - base_i:>13}{'  OVER' if over else ''}")
sys.exit(1 if failed else 0)
PY
done
# Flash of the smallest program (src/bin/minimal.rs), without and with the tables.
if command -v llvm-size >/dev/null 2>&1; then
  cargo build -q --release --target thumbv7em-none-eabihf --bin minimal --target-dir target/plain
  cargo build -q --release --target thumbv7em-none-eabihf --bin minimal --features tables --target-dir target/tables
  for build in "without tables:target/plain" "with tables:target/tables"; do
    llvm-size -A "${build#*:}/thumbv7em-none-eabihf/release/minimal" |
      awk -v what="${build%%:*}" '$1 == ".text" { t = $2 } $1 == ".rodata" { r = $2 }
        END { printf "flash of noise3 + inoise2 %s: .text %d B + .rodata %d B = %.1f KiB\n", what, t, r, (t + r) / 1024 }'
  done
else
  echo "skipped: the flash figures (no llvm-size)"
fi
exit $status
