#!/usr/bin/env bash
# make setup: install everything the project needs, idempotently (fast when already done).
#   Debian packages (setup/apt-packages.txt), the venv (requirements.txt), the catkin workspace
#   under build/.ws with this package and msgs/* linked into its src/, then catkin_make.
#   The machinery lives in dot-folders under build/ (git-ignored); outputs a person looks at go
#   to build/ too (artifacts/, graph/, test_results/).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD="$ROOT/build"
STAMPS="$BUILD/.stamps"
mkdir -p "$STAMPS"
# one setup at a time (parallel make targets, several shells)
exec 9>"$BUILD/.setup.lock"; flock 9
say() { echo "[setup] $*"; }

# 1. Debian packages, pinned, installed only when something is missing or at another version.
want=$(grep -v '^\s*#' "$ROOT/setup/apt-packages.txt" | grep -v '^\s*$')
missing=()
for spec in $want; do
  name=${spec%%=*}; ver=${spec#*=}
  have=$(dpkg-query -W -f='${Status} ${Version}' "$name" 2>/dev/null || true)
  [[ "$have" == "install ok installed $ver" ]] || missing+=("$spec")
done
if ((${#missing[@]})); then
  say "installing ${#missing[@]} Debian packages"
  SUDO=""; [[ $(id -u) == 0 ]] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" >"$BUILD/.apt.log" 2>&1 \
    || { tail -20 "$BUILD/.apt.log"; echo "[setup] error: apt-get install failed (see build/.apt.log)" >&2; exit 1; }
fi

# 2. The venv from Debian's python (rospy lives there), with the pinned requirements.
VENV="$BUILD/.venv"
[[ -x "$VENV/bin/python" ]] || { say "creating venv"; /usr/bin/python3 -m venv --system-site-packages "$VENV"; }
req_sum=$(sha256sum "$ROOT/requirements.txt" | cut -d' ' -f1)
if [[ "$(cat "$STAMPS/requirements" 2>/dev/null)" != "$req_sum" ]]; then
  say "installing requirements.txt into the venv"
  "$VENV/bin/pip" install -q --disable-pip-version-check -r "$ROOT/requirements.txt"
  echo "$req_sum" >"$STAMPS/requirements"
fi

# 3. The catkin workspace: this package, our message packages (msgs/) and the Gazebo / ros_control
#    command-line packages (compat/: gazebo_ros, controller_manager) linked into src/.
WS="$BUILD/.ws"
mkdir -p "$WS/src"
# The package folder in src/ is a real folder of links to the repository's entries, all but
# build/ and .git (no link leads back into build/, so rosrun's and roslaunch's searches never loop)
# and compat/ (its packages are linked beside it: rosrun and roslaunch would otherwise find their
# spawn_model and empty_world.launch inside my_gurdy_description too).
PKG="$WS/src/my_gurdy_description"
[[ -L "$PKG" ]] && rm -f "$PKG"
mkdir -p "$PKG"
for entry in "$ROOT"/* "$ROOT"/.[!.]*; do
  name=$(basename "$entry")
  [[ -e "$entry" && "$name" != build && "$name" != .git && "$name" != compat ]] && ln -sfn "$entry" "$PKG/$name"
done
find "$PKG" -maxdepth 1 -xtype l -delete  # entries removed from the repository
rm -f "$PKG/compat"
for pkg in "$ROOT"/msgs/*/ "$ROOT"/compat/*/; do
  [[ -f "$pkg/package.xml" ]] && ln -sfn "${pkg%/}" "$WS/src/$(basename "$pkg")"
done
export PATH="$VENV/bin:$PATH"
src_sum=$( (cd "$ROOT" && cat package.xml CMakeLists.txt setup.py msgs/*/package.xml msgs/*/CMakeLists.txt msgs/*/*/*.msg msgs/*/*/*.srv msgs/*/*/*.cfg msgs/*/*/*.action cfg/*.cfg compat/*/package.xml compat/*/CMakeLists.txt 2>/dev/null; ls scripts msgs compat compat/*/scripts) | sha256sum | cut -d' ' -f1)
if [[ "$(cat "$STAMPS/catkin" 2>/dev/null)" != "$src_sum" || ! -f "$WS/devel/setup.bash" ]]; then
  say "catkin_make in build/.ws"
  (cd "$WS" && catkin_make -DPYTHON_EXECUTABLE="$VENV/bin/python3" -DCATKIN_ENABLE_TESTING=ON >"$BUILD/.catkin_make.log" 2>&1) \
    || { tail -30 "$BUILD/.catkin_make.log"; echo "[setup] error: catkin_make failed (see build/.catkin_make.log)" >&2; exit 1; }
  echo "$src_sum" >"$STAMPS/catkin"
fi
say "ready: source $ROOT/env.sh"
