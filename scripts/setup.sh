#!/usr/bin/env bash
# Installs what stewartlab needs from Debian 12 packages (only what is missing), builds Simbody
# as a Release library from Debian's source package once (scripts/build-simbody.sh), then
# configures and builds the optimised build in build/. Idempotent: a second run only rebuilds
# what changed.
#   scripts/setup.sh                         install + build
#   BUILD_DIR=dir scripts/setup.sh           another build directory
#   STEWARTLAB_SIMBODY=system scripts/setup.sh   use Debian's Simbody binaries (about 2x slower
#                                            plant, no 7-13 minute Simbody build)
#   STEWARTLAB_SANITIZE=1 BUILD_DIR=dir scripts/setup.sh   stewartlab under AddressSanitizer and
#                                            UndefinedBehaviorSanitizer (no benchmarks)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config dpkg-dev liblapack-dev libblas-dev
  libsimbody-dev libeigen3-dev libboost-program-options-dev libhdf5-dev
  libgtest-dev libgmock-dev libbenchmark-dev libtomlplusplus-dev nlohmann-json3-dev
  zlib1g-dev libssl-dev libopenmpi-dev openmpi-bin
  libpagmo-dev libtbb-dev  # the search's optimiser (stewartlab search), and TBB, which it calls
  python3-h5py python3-numpy python3-matplotlib python3-scipy python3-pandas python3-pil
  python3-tomli-w ffmpeg
  pybind11-dev python3-dev python3-pytest
  libjs-three libjs-dygraphs chromium chromium-driver python3-selenium
  slurm-wlm munge  # python.slurm starts a one-node Slurm of its own (no service is set up)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing missing Debian packages: ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup: error: installing packages needs root; run as root or install them with:" >&2
    echo "  sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
  echo "setup: packages installed after $SECONDS s"
fi

build_dir=${BUILD_DIR:-build}
case "${STEWARTLAB_SIMBODY:-release}" in
  release)
    scripts/build-simbody.sh
    echo "setup: Simbody ready after $SECONDS s"
    prefix=$(scripts/build-simbody.sh --print-prefix)
    simbody=(-DSimbody_DIR="$prefix/lib/cmake/simbody" -DSTEWARTLAB_SIMBODY_NDEBUG=ON) ;;
  system)
    simbody=(-DSimbody_DIR="$(dirname "$(dpkg -L libsimbody-dev | grep '/SimbodyConfig.cmake$')")"
             -DSTEWARTLAB_SIMBODY_NDEBUG=OFF) ;;
  *)
    echo "setup: error: STEWARTLAB_SIMBODY must be 'release' or 'system'" >&2
    exit 2 ;;
esac
sanitize=(-DSTEWARTLAB_SANITIZE=OFF)
if [[ ${STEWARTLAB_SANITIZE:-0} == 1 ]]; then
  sanitize=(-DSTEWARTLAB_SANITIZE=ON -DSTEWARTLAB_BUILD_BENCHMARKS=OFF)
fi
# The Optimized build type is -O2 (NDEBUG only to match a Release Simbody): see CMakeLists.txt.
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Optimized "${simbody[@]}" "${sanitize[@]}" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
echo "setup: built $build_dir/apps/stewartlab"

# The Python package (python/stewartlab) importable by Debian's python3 without pip: a .pth file
# in its site directory (the user's when not root) naming this checkout's python/ folder and the
# build's, where CMake puts the compiled module stewartlab._core (python/stewartlab/__init__.py
# joins the two).
if [[ $(id -u) -eq 0 ]]; then
  site=$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])')
else
  site=$(/usr/bin/python3 -m site --user-site)
fi
mkdir -p "$site"
if [[ ${STEWARTLAB_SANITIZE:-0} == 1 && -f $site/stewartlab.pth ]]; then
  # The sanitizer build has no Python module: the .pth keeps naming the build that has one.
  echo "setup: $site/stewartlab.pth left as it was (the sanitizer build has no Python module)"
else
  printf '%s\n' "$PWD/python" "$(cd "$build_dir" && pwd)/python" > "$site/stewartlab.pth"
  echo "setup: python3 -c 'import stewartlab' works ($site/stewartlab.pth -> $PWD/python," \
    "$build_dir/python)"
fi
