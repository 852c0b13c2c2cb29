#!/usr/bin/env bash
# Installs what building and testing aviator-neck needs on a fresh Debian 12 machine with Rust
# and Python 3.11: the Debian packages (libclang for fmi-sys's bindgen, fontconfig/freetype for
# plotters, valgrind for the memory check, libtbb12 for ecospy's Ecos library) and a Python venv
# at .venv with pinned versions.
# Idempotent: what is already there is not installed again.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(libclang1-14 libclang-common-14-dev libfontconfig1-dev libfreetype-dev pkg-config valgrind
  libtbb12)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

req=tests/python/requirements.txt
stamp=.venv/.requirements.sha256
if [ -f "$req" ]; then
  want=$(sha256sum "$req" | cut -d' ' -f1)
  if [ ! -x .venv/bin/python ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
    echo "setup: creating the Python venv .venv from $req"
    python3 -m venv .venv
    .venv/bin/pip install -q --disable-pip-version-check -r "$req"
    echo "$want" > "$stamp"
  fi
fi

# ecospy's wheel ships the proxyfmu program (Ecos runs FMUs through it) without its execute bit.
for proxy in .venv/lib/python3*/site-packages/ecospy/binaries/proxyfmu; do
  if [ -f "$proxy" ] && [ ! -x "$proxy" ]; then
    echo "setup: making $proxy executable"
    chmod +x "$proxy"
  fi
done
