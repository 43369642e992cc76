#!/bin/sh
# Installs the Debian packages the lab needs, if any are missing.
#   sh tools/install-deps.sh          what building and testing need
#   sh tools/install-deps.sh bench    what `make bench` needs besides (Embree, tinyobjloader)
#   sh tools/install-deps.sh fuzz     what `make fuzz` needs besides (clang, libFuzzer)
# As root: apt-get. Otherwise: sudo apt-get (it may ask for a password) when sudo
# exists and can ask; else prints the one command to run and fails.
set -eu

case "${1:-}" in
    bench) PACKAGES="libembree-dev libtinyobjloader-dev" ;;
    fuzz)  PACKAGES="clang libclang-rt-14-dev llvm" ;;
    *)     PACKAGES="cmake make g++ pkg-config libgtest-dev libglm-dev libstb-dev libfast-float-dev
                     nlohmann-json3-dev bubblewrap tar" ;;
esac

missing=""
for p in $PACKAGES; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing="$missing $p"
    fi
done
[ -z "$missing" ] && exit 0

echo "raylab: installing missing Debian packages:$missing" >&2
if [ "$(id -u)" -eq 0 ]; then
    SUDO=""
elif command -v sudo >/dev/null 2>&1 && { sudo -n true 2>/dev/null || [ -t 0 ]; }; then
    SUDO="sudo"
else
    echo "raylab: please run:  sudo apt-get install -y$missing" >&2
    exit 1
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing
