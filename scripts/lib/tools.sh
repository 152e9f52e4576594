# Shared set-up for the scripts: installs what is missing, idempotently, and says what it does.
# Source it; it defines functions and sets ROOT. Nothing here downloads at the page's run time.

set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
TOOLS_DIR="${QSD_TOOLS_DIR:-$HOME/.cache/qsd-lab}"
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"

say() { printf '==> %s\n' "$*" >&2; }

# The wasm-bindgen version locked in Cargo.lock: the CLI must match it exactly.
wasm_bindgen_version() {
  (cd "$ROOT" && cargo metadata --format-version 1 --locked >/dev/null 2>&1 || cargo generate-lockfile >/dev/null)
  awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' "$ROOT/Cargo.lock"
}

ensure_wasm_target() {
  if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    say "adding the wasm32-unknown-unknown target"
    rustup target add wasm32-unknown-unknown >&2
  fi
}

# Installs wasm-bindgen-cli at the locked version into $TOOLS_DIR (once). Without its default
# features: they are only the TLS stack (rustls, aws-lc-sys: a C build) for downloading test
# browsers' drivers, which we never use; leaving them out makes the install minutes shorter.
ensure_wasm_bindgen() {
  local version dir
  version="$(wasm_bindgen_version)"
  dir="$TOOLS_DIR/wasm-bindgen-$version"
  if [ ! -x "$dir/bin/wasm-bindgen" ] || [ "$("$dir/bin/wasm-bindgen" --version | awk '{print $2}')" != "$version" ]; then
    say "installing wasm-bindgen-cli $version into $dir (takes a few minutes, once)"
    cargo install wasm-bindgen-cli --version "=$version" --root "$dir" --no-default-features >&2
  fi
  WASM_BINDGEN_BIN="$dir/bin"
  export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER="$WASM_BINDGEN_BIN/wasm-bindgen-test-runner"
}

# npm dev dependencies (playwright-core, binaryen for wasm-opt), installed from package-lock.json.
ensure_node_modules() {
  if [ ! -x "$ROOT/node_modules/.bin/wasm-opt" ] || [ ! -d "$ROOT/node_modules/playwright-core" ] ||
     [ "$ROOT/package.json" -nt "$ROOT/node_modules/.stamp" ]; then
    say "installing npm dev dependencies"
    if [ -f "$ROOT/package-lock.json" ]; then (cd "$ROOT" && npm ci --no-audit --no-fund >&2);
    else (cd "$ROOT" && npm install --no-audit --no-fund >&2); fi
    touch "$ROOT/node_modules/.stamp"
  fi
}

# Debian's Chromium for the browser tests (never a browser download of a test tool's own).
ensure_chromium() {
  if [ ! -x /usr/bin/chromium ]; then
    say "installing Chromium from Debian's packages"
    apt-get update >&2 && DEBIAN_FRONTEND=noninteractive apt-get install -y chromium chromium-driver >&2
  fi
}

# Builds the wasm package into web/pkg and optimises it with wasm-opt (npm binaryen).
build_wasm() {
  ensure_wasm_target
  ensure_wasm_bindgen
  ensure_node_modules
  say "building the wasm core"
  (cd "$ROOT" && cargo build --release --lib -p qsd --target wasm32-unknown-unknown --no-default-features >&2)
  "$WASM_BINDGEN_BIN/wasm-bindgen" --target web --no-typescript --out-dir "$ROOT/web/pkg" \
    "$ROOT/target/wasm32-unknown-unknown/release/qsd.wasm"
  say "optimising with wasm-opt"
  "$ROOT/node_modules/.bin/wasm-opt" -O3 --enable-bulk-memory --enable-nontrapping-float-to-int \
    --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue \
    "$ROOT/web/pkg/qsd_bg.wasm" -o "$ROOT/web/pkg/qsd_bg.wasm"
  say "web/pkg/qsd_bg.wasm: $(wc -c <"$ROOT/web/pkg/qsd_bg.wasm") bytes"
  write_build_manifest
}

# web/pkg/build.js: the build's version and each served file's SHA-256, for the offline copy
# (web/sw.js checks every file against it). A new build of anything in web/ is a new version.
write_build_manifest() {
  python3 "$ROOT/scripts/lib/build_manifest.py" "$ROOT/web"
}
