#!/usr/bin/env bash
# Fails when a function of inoise-core takes more stack than its bound on a Cortex-M4F
# (thumbv7em-none-eabihf, opt-level s, LTO): the frames the compiler reports
# (`-Z emit-stack-sizes`, through RUSTC_BOOTSTRAP on a stable toolchain) for everything the
# entry points of src/lib.rs link. One frame each, not the sum along a call chain. Also fails
# where the f32 evaluation (`stack_single`) reaches a software-f64 routine.
set -euo pipefail
cd "$(dirname "$0")"
# Every frame at most this many bytes, but for those listed below with their own bound.
bound=4096
# Known larger frames, by demangled-name pattern, with their own bounds (none at present).
exceptions=()
RUSTC_BOOTSTRAP=1 RUSTFLAGS="-Z emit-stack-sizes" \
  cargo build --quiet --release --target thumbv7em-none-eabihf
lib=target/thumbv7em-none-eabihf/release/libinoise_stack_check.a
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
(cd "$dir" && ar x "$OLDPWD/$lib")
llvm-readobj --stack-sizes "$dir"/inoise_stack_check*.o 2>/dev/null |
  python3 -c '
import re, subprocess, sys
bound, exceptions = int(sys.argv[1]), [e.rsplit(":", 1) for e in sys.argv[2:]]
text = sys.stdin.read()
entries = re.findall(r"Functions: \[(.*?)\]\s*Size: (0x[0-9A-Fa-f]+)", text)
if not entries:
    sys.exit("no stack sizes found")
names = subprocess.run(["c++filt"], input="\n".join(f for f, _ in entries), capture_output=True, text=True).stdout.split("\n")
failed, rows = False, []
for name, (_, size) in zip(names, entries):
    if "inoise_core" not in name:
        continue
    size = int(size, 16)
    name = re.sub(r"\[[0-9a-f]{16}\]", "", name).replace(": usize", "")
    limit = next((int(b) for p, b in exceptions if p in name.replace(" ", "")), bound)
    rows.append((size, limit, name))
    failed |= size > limit
for size, limit, name in sorted(rows, reverse=True)[:12]:
    flag = "  OVER" if size > limit else ""
    print(f"{size:>7} B (bound {limit:>5})  {name}{flag}")
sys.exit(1 if failed else 0)
' "$bound" "${exceptions[@]}"
# The f32 evaluation must not call software f64: no `__aeabi_d*` routine reachable from
# `stack_single` or `stack_single_boxes` (calls and tail calls followed through the
# disassembly).
llvm-objdump -dr --no-show-raw-insn "$dir"/inoise_stack_check*.o 2>/dev/null | python3 -c '
import re, sys
calls, current = {}, None
for line in sys.stdin:
    m = re.match(r"^[0-9a-f]+ <(.+)>:", line)
    if m:
        current = m.group(1)
        calls.setdefault(current, set())
        continue
    m = re.search(r"R_ARM_THM_(?:CALL|JUMP24)\s+(\S+)", line)
    if m and current:
        calls[current].add(m.group(1))
for root in ("stack_single", "stack_single_boxes"):
    if root not in calls:
        sys.exit(root + " not found in the disassembly")
    seen, todo = set(), [root]
    while todo:
        for callee in calls.get(todo.pop(), ()):
            if callee not in seen:
                seen.add(callee)
                todo.append(callee)
    soft = sorted(c for c in seen if c.startswith("__aeabi_d"))
    if soft:
        sys.exit(f"the f32 evaluation ({root}) calls software f64: " + ", ".join(soft))
    print(f"the f32 evaluation ({root}) reaches {len(seen)} functions, no __aeabi_d* among them")
'
