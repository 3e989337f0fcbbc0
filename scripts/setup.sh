# Shared by scripts/run and scripts/test: installs the Debian packages occnav needs (once) and
# builds Release into build/. Sourced, not run.
set -euo pipefail
OCCNAV_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OCCNAV_BUILD="${OCCNAV_BUILD:-$OCCNAV_ROOT/build}"
OCCNAV_JOBS="${OCCNAV_JOBS:-$(nproc 2>/dev/null || echo 2)}"

# Debian packages: build tools, libraries (docs/DESIGN.md §6), the optional renderer, plotter, oracle,
# video encoder (ffmpeg) and the browser the report tests run (chromium), the Python package's
# bindings, tests and example plots, and the single-node Slurm cluster of the cluster test.
OCCNAV_PACKAGES=(cmake g++ make pkg-config git libeigen3-dev libbox2d-dev libyaml-cpp-dev libcli11-dev
  nlohmann-json3-dev libtbb-dev libsqlite3-dev libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev libpng-dev gnuplot-nox coinor-libipopt-dev clang libclang-rt-14-dev clang-format
  ffmpeg chromium
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
  slurm-wlm munge
  libpugixml-dev)

occnav_install_packages() {
  local missing=()
  for p in "${OCCNAV_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -ne 0 ]; then
    echo "occnav: these Debian packages are missing: ${missing[*]}" >&2
    echo "occnav: run as root (or: sudo apt-get install ${missing[*]}) and try again" >&2
    exit 1
  fi
  echo "occnav: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

occnav_build() {
  local extra=("$@") log
  log="$(mktemp)"
  # Configure once (Release); later runs only rebuild what changed. Options given (e.g.
  # -DOCCNAV_WERROR=ON) are applied to an existing build folder too.
  if [ ! -f "$OCCNAV_BUILD/CMakeCache.txt" ] || [ ${#extra[@]} -gt 0 ]; then
    echo "occnav: configuring a Release build in $OCCNAV_BUILD" >&2
    if ! cmake -S "$OCCNAV_ROOT" -B "$OCCNAV_BUILD" -DCMAKE_BUILD_TYPE=Release "${extra[@]}" >"$log" 2>&1; then
      cat "$log" >&2
      rm -f "$log"
      echo "occnav: cmake configure failed" >&2
      exit 1
    fi
  fi
  echo "occnav: building in $OCCNAV_BUILD ($OCCNAV_JOBS jobs)" >&2
  if ! cmake --build "$OCCNAV_BUILD" -j"$OCCNAV_JOBS" >"$log" 2>&1; then
    grep -E -B2 -A6 "error|Error|undefined reference" "$log" | head -100 >&2 || true
    mv "$log" "$OCCNAV_BUILD/build.log"
    echo "occnav: build failed (full log: $OCCNAV_BUILD/build.log)" >&2
    exit 1
  fi
  mv "$log" "$OCCNAV_BUILD/build.log"
}
