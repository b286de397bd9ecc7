#!/usr/bin/env bash
# Shared by run.sh, test.sh and bench.sh: install what is missing, build the catkin workspace,
# and source it. Source this file; it defines functions and changes nothing by itself.

WS_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# The pyenv python3 on PATH lacks the ROS Python modules; catkin and roslaunch need Debian's.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH

ws_log() { echo "[workspace] $*" >&2; }

ws_sudo() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

# Installs every package named in config/debian-packages.txt that is not installed yet.
ws_install_deps() {
  local wanted missing=()
  wanted=$(grep -v -e '^#' -e '^[[:space:]]*$' "$WS_ROOT/config/debian-packages.txt")
  for pkg in $wanted; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  if [ ${#missing[@]} -eq 0 ]; then ws_log "all Debian packages present"; return 0; fi
  ws_log "installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  ws_sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q
  ws_sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# Builds the workspace (optimized, without debug information: -g costs a quarter of the compile
# time on the PCL and Ceres sources; WS_BUILD_TYPE=RelWithDebInfo for a debugger) and sources
# devel/setup.bash. The gtest binaries are not part of it: ws_build_tests builds them.
ws_build() {
  local jobs=${WS_JOBS:-$(nproc)}
  # catkin_make keeps an --only-pkg-with-deps whitelist in the CMake cache; a plain build clears it,
  # so ./test.sh after a partial build still builds (and tests) every package.
  local whitelist=(-DCATKIN_WHITELIST_PACKAGES=)
  case " $* " in *" --only-pkg-with-deps "*) whitelist=() ;; esac
  (cd "$WS_ROOT" && ws_compiler_cache && catkin_make -DCMAKE_BUILD_TYPE="${WS_BUILD_TYPE:-Release}" \
     -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" -DCMAKE_CXX_COMPILER_LAUNCHER="$(command -v ccache)" \
     -DCATKIN_ENABLE_TESTING=ON "${whitelist[@]}" -j"$jobs" "$@") || return 1
  ws_source
}

# ccache, where installed, keyed on paths relative to the workspace: a checkout elsewhere hits the
# objects another checkout compiled. Without ccache the launcher is empty and the compiler runs as is.
ws_compiler_cache() {
  export CCACHE_BASEDIR=$WS_ROOT CCACHE_NOHASHDIR=1
}

# Builds every test binary, all cores at once: run_tests runs the tests one at a time (-j1), and
# would build them one at a time too.
ws_build_tests() {
  (cd "$WS_ROOT/build" && ws_compiler_cache && make -k -j"${WS_JOBS:-$(nproc)}" tests)
}

ws_source() {
  set +u
  # shellcheck disable=SC1091
  source "$WS_ROOT/devel/setup.bash"
  set -u 2>/dev/null || true
}
