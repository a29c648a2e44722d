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
#    Debian's security archive keeps only its newest build of a package: when a pinned version
#    has been superseded there (apt-cache madison no longer lists it), the newer build of the
#    same Debian release is taken, with one line saying so (bump the pin to silence it).
want=$(grep -v '^\s*#' "$ROOT/setup/apt-packages.txt" | grep -v '^\s*$')
available() { apt-cache madison "$1" 2>/dev/null | awk -F'|' '{gsub(/ /, "", $2); print $2}'; }
has_version() { available "$1" | grep -xF "$2" >/dev/null; }
newest_after() {  # newest version of $1 the archive has above $2, or nothing
  local v best=""
  for v in $(available "$1"); do
    dpkg --compare-versions "$v" gt "$2" || continue
    if [[ -z "$best" ]] || dpkg --compare-versions "$v" gt "$best"; then best=$v; fi
  done
  echo "$best"
}
missing=()
updated=0
for spec in $want; do
  name=${spec%%=*}; ver=${spec#*=}
  have=$(dpkg-query -W -f='${Status} ${Version}' "$name" 2>/dev/null || true)
  [[ "$have" == "install ok installed $ver" ]] && continue
  if [[ "$have" == "install ok installed "* ]] && dpkg --compare-versions "${have##* }" gt "$ver" \
     && ! has_version "$name" "$ver"; then
    continue  # the security update installed in place of a pin the archive has dropped
  fi
  if ((!updated)); then
    SUDO=""; [[ $(id -u) == 0 ]] || SUDO=sudo
    $SUDO apt-get update -qq
    updated=1
  fi
  if ! has_version "$name" "$ver"; then
    newer=$(newest_after "$name" "$ver")
    [[ -n "$newer" ]] || { echo "[setup] error: $name=$ver is not in the archive and no newer build is" >&2; exit 1; }
    say "$name $ver is no longer in the archive: installing Debian's update $newer"
    spec="$name=$newer"
  fi
  missing+=("$spec")
done
if ((${#missing[@]})); then
  say "installing ${#missing[@]} Debian packages"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" >"$BUILD/.apt.log" 2>&1 \
    || { tail -20 "$BUILD/.apt.log"; echo "[setup] error: apt-get install failed (see build/.apt.log)" >&2; exit 1; }
fi

# 2. The venv from Debian's python (rospy lives there), with the pinned requirements.
VENV="$BUILD/.venv"
[[ -x "$VENV/bin/python" ]] || { say "creating venv"; /usr/bin/python3 -m venv --system-site-packages "$VENV"; }
# (before catkin_make: its message generators import numpy, which the requirements pin)
req_sum=$(sha256sum "$ROOT/requirements.txt" | cut -d' ' -f1)
if [[ "$(cat "$STAMPS/requirements" 2>/dev/null)" != "$req_sum" ]]; then
  say "installing requirements.txt into the venv"
  "$VENV/bin/pip" install -q --disable-pip-version-check -r "$ROOT/requirements.txt"
  echo "$req_sum" >"$STAMPS/requirements"
fi

# xacro as ROS 1 users know it ($(find) of ROS 1 packages, one-line errors): the venv's `xacro`
# command runs description/xacro_cli.py over the pinned PyPI xacro (written on every run, as pip
# rewrites its own console script when it reinstalls xacro).
cat >"$VENV/bin/xacro.tmp" <<WRAPPER
#!/bin/sh
# made by make setup: xacro with ROS 1's \$(find) (src/my_gurdy_description/description/xacro_cli.py)
PYTHONPATH="$ROOT/src\${PYTHONPATH:+:\$PYTHONPATH}" exec "$VENV/bin/python3" -m my_gurdy_description.description.xacro_cli "\$@"
WRAPPER
chmod +x "$VENV/bin/xacro.tmp" && mv -f "$VENV/bin/xacro.tmp" "$VENV/bin/xacro"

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
# 4. The web view's page: npm packages pinned by web/package-lock.json (installed in build/.web),
#    bundled by esbuild into web/dist (view.js, view.css; git-ignored, installed with web/).
WEB="$BUILD/.web"
command -v node >/dev/null && command -v npm >/dev/null \
  || { echo "[setup] error: node and npm are needed for the web view (Node 20)" >&2; exit 1; }
mkdir -p "$WEB"
lock_sum=$(cat "$ROOT/web/package.json" "$ROOT/web/package-lock.json" | sha256sum | cut -d' ' -f1)
if [[ "$(cat "$STAMPS/npm" 2>/dev/null)" != "$lock_sum" || ! -d "$WEB/node_modules" ]]; then
  say "installing the web view's npm packages (web/package-lock.json) into build/.web"
  cp "$ROOT/web/package.json" "$ROOT/web/package-lock.json" "$WEB/"
  (cd "$WEB" && npm ci --no-audit --no-fund --loglevel=error >"$BUILD/.npm.log" 2>&1) \
    || { tail -20 "$BUILD/.npm.log"; echo "[setup] error: npm ci failed (see build/.npm.log)" >&2; exit 1; }
  echo "$lock_sum" >"$STAMPS/npm"
  rm -f "$STAMPS/web_bundle"
fi
bundle_sum=$(cat "$ROOT"/web/src/* | sha256sum | cut -d' ' -f1)
if [[ "$(cat "$STAMPS/web_bundle" 2>/dev/null)" != "$bundle_sum" || ! -f "$ROOT/web/dist/view.js" ]]; then
  say "bundling the web view (esbuild) into web/dist"
  NODE_PATH="$WEB/node_modules" "$WEB/node_modules/.bin/esbuild" "$ROOT/web/src/main.js" --bundle \
    --format=esm --minify --target=es2020 --outfile="$ROOT/web/dist/view.js" --log-level=warning \
    || { echo "[setup] error: bundling the web view failed" >&2; exit 1; }
  echo "$bundle_sum" >"$STAMPS/web_bundle"
fi
# Byte-code caches of the generated messages and of the package (unchanged files are skipped):
# with PYTHONDONTWRITEBYTECODE set, Python reads caches but never writes them, and compiling
# the message modules from source cost every node ~0.25 s of CPU at start.
"$VENV/bin/python3" -m compileall -q -j 0 "$WS/devel/lib/python3/dist-packages" "$ROOT/src" \
  "$ROOT/test" >/dev/null || true   # a file that does not compile fails its tests instead
# roslaunch's core parameters (/rosversion, /rosdistro) captured once instead of two rosversion
# processes per launch: env.sh points ROS_ETC_DIR at build/.etc_ros (tools/etc_ros.py)
PYTHONPATH="$ROOT/src" "$VENV/bin/python3" -m my_gurdy_description.tools.etc_ros "$BUILD/.etc_ros" \
  || { echo "[setup] error: writing build/.etc_ros failed" >&2; exit 1; }
say "ready: source $ROOT/env.sh"
