#!/usr/bin/env bash
# Builds Simbody 3.7 from Debian's own source package as an optimised Release library (with
# NDEBUG) into $STEWARTLAB_SIMBODY_PREFIX (default /opt/stewartlab/simbody-3.7 as root,
# ~/.cache/stewartlab/simbody-3.7 otherwise), once: a later run finds it and returns at once.
#   scripts/build-simbody.sh                 build (if not built yet)
#   scripts/build-simbody.sh --print-prefix  print where it is (or goes) The Debian binary package keeps Simbody's internal checks on
# and runs the closed-chain plant about 2x slower (README, performance).
# The source download uses a private apt configuration that turns this machine's own Debian
# entries into deb-src entries; the system's configuration is untouched.
set -euo pipefail
if [[ $(id -u) -eq 0 ]]; then
  prefix=${STEWARTLAB_SIMBODY_PREFIX:-/opt/stewartlab/simbody-3.7}
else
  prefix=${STEWARTLAB_SIMBODY_PREFIX:-$HOME/.cache/stewartlab/simbody-3.7}
fi
if [[ ${1:-} == --print-prefix ]]; then
  echo "$prefix"
  exit 0
fi
marker="$prefix/.stewartlab-build-complete"
if [[ -f "$marker" ]]; then
  exit 0
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/parts" "$work/lists/partial"
# deb-src twins of the machine's Debian entries, in both apt formats.
for f in /etc/apt/sources.list.d/*.sources; do
  [[ -f "$f" ]] && sed 's/^Types: deb$/Types: deb-src/' "$f" > "$work/parts/$(basename "$f")"
done
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
  [[ -f "$f" ]] && sed -n 's/^deb /deb-src /p' "$f" >> "$work/parts/from-lists.list"
done
apt_private=(-o Dir::Etc::SourceList=/dev/null -o Dir::Etc::SourceParts="$work/parts"
             -o Dir::State::Lists="$work/lists" -o APT::Sandbox::User=root)
echo "build-simbody: fetching Debian's simbody source package"
apt-get "${apt_private[@]}" update -qq || true  # an entry without sources is not fatal
(cd "$work" && apt-get "${apt_private[@]}" source --download-only -qq simbody)
dsc=$(ls "$work"/simbody_*.dsc | head -n 1)
# apt checked the files against the signed archive index; dpkg-source has no keyring for the
# uploader's own signature and says so.
dpkg-source -x "$dsc" "$work/src" >"$work/unpack.log" 2>&1 ||
  { cat "$work/unpack.log" >&2; echo "build-simbody: unpacking the source failed" >&2; exit 1; }

echo "build-simbody: building a Release Simbody into $prefix (about 7-13 minutes on 2 cores)"
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$prefix" -DBUILD_VISUALIZER=OFF -DBUILD_EXAMPLES=OFF \
  -DBUILD_TESTING=OFF -DINSTALL_DOCS=OFF -DSIMBODY_VISUALIZER_INSTALL_DIR="$prefix/libexec" \
  >"$work/configure.log" 2>&1 || { cat "$work/configure.log" >&2; exit 1; }
cmake --build "$work/build" -j"$(nproc)" >"$work/build.log" 2>&1 ||
  { tail -n 50 "$work/build.log" >&2; echo "build-simbody: build failed" >&2; exit 1; }
cmake --install "$work/build" >/dev/null
touch "$marker"
echo "build-simbody: installed $prefix"
