#!/usr/bin/env bash
# Runs every `cargo run --example` and `cargo bench` command the README quotes for its
# figures, and builds and runs its C example, so that a renamed flag, example, benchmark or C
# function fails CI instead of leaving the README wrong. Examples run as quoted, with flags appended that shrink them (a later flag wins) and
# send their images to a temporary directory; benches run in criterion's `--test` mode (each
# benchmark once, not timed). Needs the Rust toolchain only. Run from anywhere in the clone.
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Each command inside backticks, a span broken over lines joined again; `N` stands for a
# number the README varies, taken as 4.
commands=$(python3 - <<'EOF'
import re
text = open("README.md").read()
spans = []
# Shell blocks: one command per line, comments dropped; other code blocks are not commands.
for lang, body in re.findall(r"^```(\w*)\n(.*?)^```", text, flags=re.S | re.M):
    if lang in ("sh", "bash"):
        spans += [line.split("#")[0] for line in body.splitlines()]
prose = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)
spans += re.findall(r"`([^`]+)`", prose)
for span in spans:
    cmd = " ".join(span.split())
    if re.match(r"cargo (run|bench) ", cmd):
        print(cmd.replace(" N ", " 4 "))
EOF
)
[ -n "$commands" ] || { echo "no cargo run or cargo bench commands found in README.md"; exit 1; }

# Flags that make each example's run small; every example must be listed here.
shrink() {
  case "$1" in
    figure1) echo "--width 40 --height 25 --truth 4 --repeat 1 --out $tmp/figure1.png" ;;
    figure3) echo "--width 40 --height 25 --truth 4 --repeat 1 --out $tmp/figure3.png" ;;
    bump) echo "--width 40 --height 25 --truth 4 --repeat 1 --out $tmp/bump.png" ;;
    tile) echo "--size 16 --truth 4 --out $tmp/tile.png" ;;
    quickstart) echo "" ;;
    *) echo "README quotes example '$1', which scripts/readme_commands.sh does not know" >&2; return 1 ;;
  esac
}

count=0
while IFS= read -r cmd; do
  count=$((count + 1))
  read -r -a words <<<"$cmd"
  # `-q` right after `cargo run`/`cargo bench`, before any `--`.
  words=("${words[0]}" "${words[1]}" -q "${words[@]:2}")
  if [ "${words[1]}" = run ]; then
    example=""
    for ((i = 0; i < ${#words[@]}; i++)); do
      [ "${words[i]}" = --example ] && example=${words[i + 1]}
    done
    extra=$(shrink "$example")
    has_sep=""
    for w in "${words[@]}"; do [ "$w" = -- ] && has_sep=1; done
    if [ -n "$has_sep" ]; then run=("${words[@]}"); else run=("${words[@]}" --); fi
    # shellcheck disable=SC2206
    run+=($extra)
    echo "-- ${run[*]}"
    "${run[@]}" </dev/null >/dev/null 2>"$tmp/err" || { cat "$tmp/err"; echo "README command failed: $cmd"; exit 1; }
  else
    if [[ " $cmd " == *" -- "* ]]; then run=("${words[@]}" --test); else run=("${words[@]}" -- --test); fi
    echo "-- ${run[*]}"
    out=$("${run[@]}" </dev/null 2>"$tmp/err") || { cat "$tmp/err"; echo "README command failed: $cmd"; exit 1; }
    # A filter that matches nothing runs nothing: that is a stale command too.
    grep -q "Success" <<<"$out" || { echo "$out"; echo "README command ran no benchmark: $cmd"; exit 1; }
  fi
done <<<"$commands"
echo "all $count cargo run/bench commands quoted in README.md ran"

# The C section: its example, wrapped in a main, built with the README's two link lines (the
# static and the shared library) and run. Needs the libraries (crates/inoise-c/ci.sh builds
# them) and a C compiler.
if [ -f target/release/libinoise.a ] && [ -f target/release/libinoise.so ] && command -v cc >/dev/null 2>&1; then
  python3 - "$tmp" <<'EOF'
import re, sys
tmp = sys.argv[1]
text = open("README.md").read()
section = text[text.index("### From C and C++"):]
section = section[: section.index("\n#", 1)]
(example,) = re.findall(r"^```c\n(.*?)^```", section, flags=re.S | re.M)
with open(f"{tmp}/app.c", "w") as f:
    f.write("#include <stdio.h>\n#include <inoise.h>\nint main(void) {\n" + example + "return 0;\n}\n")
shell = re.findall(r"^```sh\n(.*?)^```", section, flags=re.S | re.M)[0]
links = [l.split("#")[0].strip() for l in shell.splitlines()]
with open(f"{tmp}/link.sh", "w") as f:
    for l in links:
        if l.startswith("ln "):
            f.write(l + "\n")
        if l.startswith("cc "):
            f.write(l.replace("app.c", f"{tmp}/app.c").replace("-o app", f"-o {tmp}/app") + f" -Wall -Wextra -Werror && {tmp}/app\n")
EOF
  while IFS= read -r line; do
    echo "-- ${line%% && *}"
    out=$(bash -c "$line" </dev/null) || { echo "README's C example failed to build or run"; exit 1; }
    if [[ "$line" == *" && "* ]]; then
      [[ "$out" =~ ^-?[0-9] ]] || { echo "README's C example printed '$out', not a number"; exit 1; }
    fi
  done <"$tmp/link.sh"
  echo "README's C example built against both libraries and ran"
else
  echo "SKIPPED: README's C example (no target/release/libinoise.{a,so} or no cc; crates/inoise-c/ci.sh builds them)"
fi

# The Python section's example, in the venv python/ci.sh made (which installed the package).
py=python/target/ci-venv/bin/python
if [ -x "$py" ] && "$py" -c "import inoise" >/dev/null 2>&1; then
  python3 - "$tmp" <<'EOF'
import re, sys
text = open("README.md").read()
section = text[text.index("### From Python"):]
section = section[: section.index("\n#", 1)]
(example,) = re.findall(r"^```python\n(.*?)^```", section, flags=re.S | re.M)
open(f"{sys.argv[1]}/example.py", "w").write(example)
EOF
  echo "-- the README's Python example"
  "$py" "$tmp/example.py" </dev/null || { echo "README's Python example failed"; exit 1; }
  echo "README's Python example ran"
else
  echo "SKIPPED: README's Python example (no python/target/ci-venv with inoise installed; python/ci.sh makes it)"
fi
