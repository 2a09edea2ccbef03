#!/usr/bin/env bash
# Fuzzes the scenario boundary with cargo-fuzz (libFuzzer), a fixed number of
# iterations per target, then prints `iterations` and `crashes` for each:
#
#   bash scripts/fuzz.sh              200,000 iterations per target
#   bash scripts/fuzz.sh 1000000      that many per target
#   FUZZ_TARGETS=fragment bash scripts/fuzz.sh 50000   only these targets
#
# Targets (fuzz/fuzz_targets/): `scenario` — bytes → UTF-8 → scenario::run_text, each
# time-domain run's step budget lowered to 20,000 and sweeps cancelled after 0.5 s so
# one input costs milliseconds; `fragment` — the share link decoder
# scenario::decode_fragment, checked against the base64 crate. Both assert the
# project's rule (Ok with finite numbers, or an Err naming its field) and never panic.
#
# Installs what it needs, idempotently: cargo-fuzz from crates.io, a C++ compiler
# (libfuzzer-sys builds libFuzzer from C++) from Debian's packages. cargo-fuzz wants
# nightly for -Z flags; RUSTC_BOOTSTRAP=1 lets the stable toolchain accept them.
# Builds in release mode with debug assertions and overflow checks (-O -a) and no
# sanitizer (-s none): the core has no `unsafe`, so AddressSanitizer would only slow
# the run; overflow checks turn silent integer wrap-around into crashes.
# Crash inputs land in fuzz/artifacts/TARGET/; the growing corpus in fuzz/corpus/TARGET/
# (both ignored by git), seeded from examples/*.json.
set -euo pipefail
cd "$(dirname "$0")/.."

runs="${1:-200000}"
if ! [[ "$runs" =~ ^[0-9]+$ ]]; then
  echo "fuzz: iterations must be a whole number, got '$runs'" >&2
  exit 2
fi
read -r -a targets <<<"${FUZZ_TARGETS:-scenario fragment}"
say() { printf 'fuzz: %s\n' "$*"; }

# --- tools ---------------------------------------------------------------------
if cargo fuzz --version >/dev/null 2>&1; then
  say "skip: cargo-fuzz ($(cargo fuzz --version 2>/dev/null | head -1))"
else
  say "install: cargo install cargo-fuzz --version ^0.13 (takes ~1 min)"
  cargo install cargo-fuzz --version '^0.13'
fi
if command -v c++ >/dev/null 2>&1 || command -v g++ >/dev/null 2>&1 || command -v clang++ >/dev/null 2>&1; then
  say "skip: C++ compiler ($(command -v c++ || command -v g++ || command -v clang++))"
else
  say "install: apt-get install g++"
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y g++
fi
export RUSTC_BOOTSTRAP=1
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"
FUZZ_FLAGS=(-O -a -s none)

# --- seed corpora ----------------------------------------------------------------
mkdir -p fuzz/corpus/scenario fuzz/corpus/fragment
b64url() { base64 -w0 <"$1" | tr '+/' '-_' | tr -d '='; }
for f in examples/*.json; do
  name="$(basename "$f" .json)"
  [[ -e "fuzz/corpus/scenario/seed-$name" ]] || cp "$f" "fuzz/corpus/scenario/seed-$name"
  [[ -e "fuzz/corpus/fragment/seed-$name" ]] || printf '#s=%s' "$(b64url "$f")" >"fuzz/corpus/fragment/seed-$name"
done
printf '{"version":1,"kind":"jenkins"}' >fuzz/corpus/scenario/seed-minimal
printf 'eyJ2ZXJzaW9uIjoxLCJraW5kIjoiaGVydHoifQ' >fuzz/corpus/fragment/seed-minimal

# --- build and run ---------------------------------------------------------------
say "build: cargo fuzz build ${FUZZ_FLAGS[*]}"
cargo fuzz build "${FUZZ_FLAGS[@]}"

declare -A iterations crashes
status=0
for t in "${targets[@]}"; do
  mkdir -p "fuzz/artifacts/$t"
  before="$(find "fuzz/artifacts/$t" -type f | wc -l)"
  log="$(mktemp)"
  say "run: $t, $runs iterations"
  set +e
  cargo fuzz run "${FUZZ_FLAGS[@]}" "$t" "fuzz/corpus/$t" -- \
    -runs="$runs" -dict=fuzz/scenario.dict -max_len=8192 -timeout=20 \
    -rss_limit_mb=4096 -print_final_stats=1 2>&1 | tee "$log" | grep --line-buffered -a -E '^(#[0-9]+[[:space:]]+(INITED|DONE|pulse)|==|SUMMARY|.*(panicked|Test unit written|Slowest unit))' || true
  rc="${PIPESTATUS[0]}"
  set -e
  after="$(find "fuzz/artifacts/$t" -type f | wc -l)"
  iterations[$t]="$(grep -a -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}' | tail -1 || true)"
  crashes[$t]=$(( after - before ))
  if (( rc != 0 && crashes[$t] == 0 )); then crashes[$t]=1; fi
  if (( rc != 0 )); then
    status=1
    say "$t: libFuzzer exited $rc; see the log above and fuzz/artifacts/$t/"
  fi
  rm -f "$log"
done

echo
for t in "${targets[@]}"; do
  printf 'fuzz: %-9s iterations %s  crashes %s\n' "$t" "${iterations[$t]:-0}" "${crashes[$t]}"
done
exit "$status"
