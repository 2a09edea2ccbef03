#!/usr/bin/env bash
# Builds the web page: wasm, wasm-bindgen glue, wasm-opt, dist/ and the single-file
# build. Every setting comes from wasm-pack.toml (read by scripts/webcfg.py):
#   1. cargo build -p <package> --lib --target wasm32-unknown-unknown --profile <profile>
#      [--features <features>]
#   2. wasm-bindgen --target web        -> <out_dir>/
#      wasm-bindgen --target no-modules -> <out_dir>/no-modules/
#      scripts/web/loader.js            -> <out_dir>/<out_name>-loader.js
#   3. node_modules/.bin/wasm-opt <args> on each *_bg.wasm (if [wasm-opt] enabled)
#   3b. [fast] (if enabled): the same crate with the fast profile and features, wasm-bindgen
#      --target no-modules (its glue must be the small module's, byte for byte), then
#      wasm-opt <fast args> -> <out_dir>/no-modules/<out_name>_fast_bg.wasm
#   4. scripts/gen_presets.py: www/js/presets.js from examples/*.json; then
#      <site>/ copied to <dist dir>/ (TypeScript declarations left out)
#   5. scripts/web/stamp_build.py: the build id stamped into every file, build.json
#      (the precache manifest, SHA-256 of each file) and the service worker's file list
#   6. scripts/make_single_file.py -> <single_file>, if set and <site>/<page> exists
#   7. scripts/web/precompress.mjs: .br and .gz copies beside the files in <dist dir>/
# Runs scripts/install-deps.sh --web first unless RAILIMPACT_SKIP_INSTALL=1
# (scripts/test-all.sh sets it: it has installed everything already).
set -euo pipefail
cd "$(dirname "$0")/.."

say() { printf 'build-web: %s\n' "$*"; }
die() { printf 'build-web: ERROR: %s\n' "$*" >&2; exit 1; }
size() { stat -c %s "$1"; }

if [[ "${RAILIMPACT_SKIP_INSTALL:-0}" != 1 ]]; then
  bash scripts/install-deps.sh --web
fi

cfg="$(python3 scripts/webcfg.py shell)" || die "cannot read wasm-pack.toml"
eval "$cfg"

want_bindgen="$(python3 scripts/webcfg.py lock-version wasm-bindgen)"
have_bindgen="$(wasm-bindgen --version 2>/dev/null | awk '{print $2}' || true)"
[[ "$have_bindgen" == "$want_bindgen" ]] \
  || die "wasm-bindgen CLI is '${have_bindgen:-missing}', Cargo.lock wants $want_bindgen: run scripts/install-deps.sh --web"
wasm_opt=node_modules/.bin/wasm-opt
if (( CFG_WASM_OPT_ENABLED )); then
  [[ -x "$wasm_opt" ]] || die "$wasm_opt missing: run scripts/install-deps.sh --web"
fi

# Both are deleted and rebuilt below: never when git tracks a file in them.
for d in "$CFG_OUT_DIR" "$CFG_DIST_DIR"; do
  [[ -z "$(git ls-files -- "$d" | head -n 1)" ]] || die "$d holds files tracked by git; it must be build output only"
done

# cargo build of the lib for wasm32 with profile $1 and the comma-separated features $2
build_wasm() {
  local features=()
  [[ -z "$2" ]] || features=(--features "$2")
  say "cargo build -p $CFG_PACKAGE --lib --target wasm32-unknown-unknown --profile $1 ${features[*]}"
  cargo build -p "$CFG_PACKAGE" --lib --target wasm32-unknown-unknown --profile "$1" "${features[@]}"
}

t0=$SECONDS
build_wasm "$CFG_PROFILE" "$CFG_FEATURES"
target_dir="$(cargo metadata --format-version 1 --no-deps | python3 -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')"
raw="$target_dir/wasm32-unknown-unknown/$CFG_PROFILE/$CFG_ARTIFACT"
[[ -f "$raw" ]] || die "cargo produced no $raw"
say "raw wasm: $raw ($(size "$raw") bytes)"

# Fresh output: stale glue of another version must never be served.
rm -rf "$CFG_OUT_DIR"
mkdir -p "$CFG_OUT_DIR"
bg_files=()
for t in "${CFG_TARGETS[@]}"; do
  case "$t" in
    web) dir="$CFG_OUT_DIR" ;;
    no-modules) dir="$CFG_OUT_DIR/no-modules" ;;
  esac
  say "wasm-bindgen --target $t --out-dir $dir --out-name $CFG_OUT_NAME"
  wasm-bindgen --target "$t" --out-dir "$dir" --out-name "$CFG_OUT_NAME" "$raw"
  bg_files+=("$dir/${CFG_OUT_NAME}_bg.wasm")
done
loader="$CFG_OUT_DIR/$CFG_OUT_NAME-loader.js"
sed "s/__OUT_NAME__/$CFG_OUT_NAME/g" scripts/web/loader.js > "$loader"
say "loader: $loader"

# The targets differ only in their JS glue, so their _bg.wasm are normally the same
# bytes: wasm-opt (~8 s) then runs once and the result is reused.
opt_in="" opt_out=""
if (( CFG_WASM_OPT_ENABLED )); then
  opt_in="$(mktemp)" opt_out="$(mktemp)"
  trap 'rm -f "$opt_in" "$opt_out"' EXIT
fi
for f in "${bg_files[@]}"; do
  before=$(size "$f")
  if (( ! CFG_WASM_OPT_ENABLED )); then
    say "wasm-opt disabled in wasm-pack.toml: $f $before bytes"
  elif [[ -s "$opt_out" ]] && cmp -s "$f" "$opt_in"; then
    cp "$opt_out" "$f"
    say "wasm-opt (same input as before, result reused): $f $before -> $(size "$f") bytes"
  else
    cp "$f" "$opt_in"
    "$wasm_opt" "${CFG_WASM_OPT_ARGS[@]}" "$f" -o "$opt_out"
    cp "$opt_out" "$f"
    say "wasm-opt ${CFG_WASM_OPT_ARGS[*]}: $f $before -> $(size "$f") bytes"
  fi
done

if (( CFG_FAST_ENABLED )); then
  build_wasm "$CFG_FAST_PROFILE" "$CFG_FAST_FEATURES"
  raw_fast="$target_dir/wasm32-unknown-unknown/$CFG_FAST_PROFILE/$CFG_ARTIFACT"
  [[ -f "$raw_fast" ]] || die "cargo produced no $raw_fast"
  fast_tmp="$(mktemp -d)"
  wasm-bindgen --target no-modules --out-dir "$fast_tmp" --out-name "$CFG_OUT_NAME" "$raw_fast"
  # one glue serves both modules only if they export and import the same
  cmp -s "$fast_tmp/$CFG_OUT_NAME.js" "$CFG_OUT_DIR/no-modules/$CFG_OUT_NAME.js" \
    || die "the fast module's glue differs from the small module's (profiles $CFG_PROFILE, $CFG_FAST_PROFILE)"
  fast="$CFG_OUT_DIR/no-modules/${CFG_OUT_NAME}_fast_bg.wasm"
  if (( CFG_WASM_OPT_ENABLED )); then
    "$wasm_opt" "${CFG_FAST_WASM_OPT_ARGS[@]}" "$fast_tmp/${CFG_OUT_NAME}_bg.wasm" -o "$fast"
    say "fast module, wasm-opt ${CFG_FAST_WASM_OPT_ARGS[*]}: $fast $(size "$fast_tmp/${CFG_OUT_NAME}_bg.wasm") -> $(size "$fast") bytes"
  else
    cp "$fast_tmp/${CFG_OUT_NAME}_bg.wasm" "$fast"
    say "fast module (wasm-opt disabled): $fast $(size "$fast") bytes"
  fi
  rm -rf "$fast_tmp"
else
  say "fast module disabled in wasm-pack.toml"
fi

python3 scripts/gen_presets.py # www/js/presets.js from examples/*.json
say "copy $CFG_SITE/ -> $CFG_DIST_DIR/"
rm -rf "$CFG_DIST_DIR"
mkdir -p "$CFG_DIST_DIR"
# tar keeps the tree as it is; TypeScript declarations are no use to a browser
tar -C "$CFG_SITE" --exclude='*.d.ts' -cf - . | tar -C "$CFG_DIST_DIR" -xf -

if [[ -f "$CFG_DIST_DIR/sw.js" ]]; then
  single_rel=""
  [[ -z "$CFG_SINGLE_FILE" ]] || single_rel="$(python3 -c 'import os,sys; print(os.path.relpath(sys.argv[1], sys.argv[2]))' "$CFG_SINGLE_FILE" "$CFG_DIST_DIR")"
  python3 scripts/web/stamp_build.py --dir "$CFG_DIST_DIR" --page "$CFG_DIST_PAGE" --single "$single_rel"
else
  say "NOTE: no $CFG_SITE/sw.js: build not stamped, no build.json"
fi

if [[ -z "$CFG_SINGLE_FILE" ]]; then
  say "single-file build disabled in wasm-pack.toml"
elif [[ ! -f "$CFG_DIST_DIR/$CFG_DIST_PAGE" ]]; then
  say "NOTE: no $CFG_SITE/$CFG_DIST_PAGE yet: single-file build skipped"
else
  pkg_rel="$(python3 -c 'import os,sys; print(os.path.relpath(sys.argv[1], os.path.dirname(os.path.join(sys.argv[2], sys.argv[3]))))' \
    "$CFG_OUT_DIR" "$CFG_SITE" "$CFG_DIST_PAGE")"
  python3 scripts/make_single_file.py \
    --site "$CFG_DIST_DIR" --page "$CFG_DIST_PAGE" --out "$CFG_SINGLE_FILE" \
    --wasm "$CFG_DIST_DIR/${CFG_OUT_DIR#"$CFG_SITE"/}/no-modules/${CFG_OUT_NAME}_bg.wasm" \
    --glue "$pkg_rel/no-modules/$CFG_OUT_NAME.js"
fi
node scripts/web/precompress.mjs "$CFG_DIST_DIR"
say "done in $((SECONDS - t0)) s: $CFG_DIST_DIR/"
