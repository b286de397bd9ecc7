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

# Builds the workspace (Release with assertions kept, tests included) and sources devel/setup.bash.
ws_build() {
  local jobs=${WS_JOBS:-$(nproc)}
  # catkin_make keeps an --only-pkg-with-deps whitelist in the CMake cache; a plain build clears it,
  # so ./test.sh after a partial build still builds (and tests) every package.
  local whitelist=(-DCATKIN_WHITELIST_PACKAGES=)
  case " $* " in *" --only-pkg-with-deps "*) whitelist=() ;; esac
  (cd "$WS_ROOT" && catkin_make -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCATKIN_ENABLE_TESTING=ON "${whitelist[@]}" -j"$jobs" "$@") ||
    return 1
  ws_source
}

ws_source() {
  set +u
  # shellcheck disable=SC1091
  source "$WS_ROOT/devel/setup.bash"
  set -u 2>/dev/null || true
}
