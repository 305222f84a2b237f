#!/usr/bin/env bash
# Seeds the fuzz corpora: fuzz/seed_corpus.sh OUT_DIR makes OUT_DIR/<target>/
# from scenarios/ (every TOML target), the spec strings of the tests
# (sweep_spec, constraints) and the hand-written fuzz/seeds/<target>/. Each
# seed is named by its hash, so rerunning adds nothing twice; what libFuzzer
# adds to OUT_DIR stays (it is a build product, not committed).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:?usage: fuzz/seed_corpus.sh OUT_DIR}"

add() {  # add TARGET FILE
  mkdir -p "$out/$1"
  cp "$2" "$out/$1/seed-$(sha1sum <"$2" | cut -c1-16)"
}
add_text() {  # add_text TARGET TEXT (C escapes decoded)
  local tmp
  tmp="$(mktemp)"
  python3 -c 'import codecs, sys; sys.stdout.write(codecs.decode(sys.argv[1], "unicode_escape"))' "$2" >"$tmp"
  add "$1" "$tmp"
  rm -f "$tmp"
}
# The first string-literal argument of each call to one of the functions named.
literals() {  # literals FILE FUNCTION...
  local f="$1" names
  shift
  names="$(IFS='|'; echo "$*")"
  grep -oE "\\b($names)\\(\"([^\"\\\\]|\\\\.)*\"" "$f" | sed -E 's/^[a-z_]+\("//; s/"$//'
}

for target in scenario emit_header sweep_spec uncertainty_spec equations constraints data_csv; do mkdir -p "$out/$target"; done
for f in "$root"/scenarios/*.toml "$root"/scenarios/examples/*.toml; do
  for target in scenario emit_header sweep_spec uncertainty_spec; do add "$target" "$f"; done
done
while IFS= read -r s; do add_text sweep_spec "$s"; done < <(literals "$root/tests/scenario/sweep_spec_test.cpp" parse_vary vary_error)
while IFS= read -r s; do add_text constraints "$s"; done < <(literals "$root/tests/studies/constraints_test.cpp" parse_constraints error_of)
for dir in "$root"/fuzz/seeds/*/; do
  for f in "$dir"*; do add "$(basename "$dir")" "$f"; done
done
for target in "$out"/*/; do echo "$(basename "$target"): $(ls "$target" | wc -l) inputs"; done
