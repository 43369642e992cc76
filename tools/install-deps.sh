#!/bin/sh
# Installs what the lab needs, if anything is missing.
#   sh tools/install-deps.sh            what building and testing need
#   sh tools/install-deps.sh bench      what `make bench` needs besides (Embree, tinyobjloader)
#   sh tools/install-deps.sh fuzz       what `make fuzz` needs besides (clang, libFuzzer)
#   sh tools/install-deps.sh platforms  what `make test-platforms` needs besides (mingw-w64,
#                                       wine, libc++, g++-11)
#   sh tools/install-deps.sh similarity what `make similarity` and the class's similarity need:
#                                       Node.js and npm, then Dolos (@dodona/dolos-lib) with
#                                       `npm ci` into build/similarity/ (grader/similarity/
#                                       package-lock.json; node-gyp builds its parsers)
#   sh tools/install-deps.sh grader     a grading machine (the Gradescope, PrairieLearn or
#                                       Autolab image: grader/package/Dockerfile)
#
# In the lab's own tree the libraries come from Debian's packages. A packed lab (the
# student handout, the Gradescope package) carries them in third_party/, and needs only
# CMake and a C++ compiler: on macOS or Windows this script installs nothing and says
# what to install if one is missing.
# Debian/Ubuntu as root: apt-get. Otherwise: sudo apt-get (it may ask for a password)
# when sudo exists and can ask; else prints the one command to run and fails.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)

# Packages apt may install; OPTIONAL ones are skipped where this apt does not know them
# (Ubuntu 22.04 has no libfast-float-dev): the bundled copy serves then.
OPTIONAL=""
DOLOS=0
case "${1:-}" in
    bench)     PACKAGES="libembree-dev libtinyobjloader-dev" ;;
    fuzz)      PACKAGES="clang libclang-rt-14-dev llvm" ;;
    platforms) PACKAGES="g++-mingw-w64-x86-64-posix wine64 clang-14 libc++-14-dev libc++abi-14-dev g++-11" ;;
    similarity) PACKAGES="python3 make g++"; DOLOS=1
               # Node.js with its npm: Debian's nodejs and npm, unless a Node.js is there
               # already (NodeSource's nodejs carries npm and conflicts with Debian's npm)
               command -v node >/dev/null 2>&1 || PACKAGES="$PACKAGES nodejs"
               command -v npm >/dev/null 2>&1 || PACKAGES="$PACKAGES npm" ;;
    grader)    PACKAGES="cmake make g++ bubblewrap tar unzip libarchive-dev"
               OPTIONAL="libgtest-dev libglm-dev libstb-dev libfast-float-dev nlohmann-json3-dev" ;;
    *)         if [ -d "$here/third_party" ]; then
                   PACKAGES=""
               else
                   # chromium and a Japanese font: the report's check in a real browser;
                   # python3-jsonschema: the grading packages' results checked against
                   # their platforms' schemas (grader/schemas/), raytracer --pixel --json
                   # against docs/pixel-trace.schema.json; clang-format: the check
                   # that the C++ files are formatted (lab.format)
                   PACKAGES="cmake make g++ pkg-config libgtest-dev libglm-dev libstb-dev libfast-float-dev
                             nlohmann-json3-dev libarchive-dev bubblewrap tar unzip chromium fonts-noto-cjk python3-jsonschema
                             clang-format"
               fi ;;
esac

# A packed lab: CMake and a compiler are all it needs.
if [ -z "$PACKAGES" ]; then
    cxx=""
    for c in c++ g++ clang++; do command -v "$c" >/dev/null 2>&1 && cxx=$c && break; done
    if command -v cmake >/dev/null 2>&1 && [ -n "$cxx" ]; then
        exit 0
    fi
    if command -v apt-get >/dev/null 2>&1; then
        PACKAGES="cmake make g++"
    elif [ "$(uname -s)" = Darwin ]; then
        echo "raylab: CMake and a C++ compiler are needed. Install them with:" >&2
        echo "  xcode-select --install     (the compiler: Xcode's command line tools)" >&2
        echo "  brew install cmake         (or the installer from https://cmake.org/download/)" >&2
        exit 1
    else
        echo "raylab: CMake (3.21 or newer) and a C++17 compiler are needed; please install them." >&2
        exit 1
    fi
fi

if ! command -v dpkg-query >/dev/null 2>&1; then
    echo "raylab: this is not Debian or Ubuntu; please install the equivalents of:" $PACKAGES >&2
    exit 1
fi

# Dolos from npm into build/similarity/, exactly the versions of our package-lock.json;
# nothing to do when that lock file is what was installed last.
finish() {
    [ "$DOLOS" = 1 ] || exit 0
    lock=$here/grader/similarity/package-lock.json
    dir=$here/build/similarity
    if cmp -s "$lock" "$dir/installed-lock.json" && [ -d "$dir/node_modules/@dodona/dolos-lib" ]; then
        exit 0
    fi
    mkdir -p "$dir"
    rm -f "$dir/installed-lock.json"
    cp "$here/grader/similarity/package.json" "$lock" "$dir/"
    # node-gyp compiles the parsers against the headers of the Node.js that runs it. They
    # come with the package (Debian's npm brings libnode-dev; NodeSource's nodejs has
    # them) under its prefix: pointed there, node-gyp downloads nothing (its download
    # needs a newer Node.js than Debian 12's 18).
    nodedir=""
    prefix=$(dirname "$(dirname "$(readlink -f "$(command -v node)")")")
    [ -f "$prefix/include/node/common.gypi" ] && nodedir="--nodedir=$prefix"
    echo "raylab: installing Dolos into build/similarity (npm ci; its parsers are compiled, a few minutes)" >&2
    if ! (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error $nodedir >npm-ci.log 2>&1); then
        echo "raylab: npm ci failed in $dir (its log: $dir/npm-ci.log); the last lines:" >&2
        tail -n 5 "$dir/npm-ci.log" >&2
        exit 1
    fi
    cp "$lock" "$dir/installed-lock.json"
    exit 0
}

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
missing=""
for p in $PACKAGES; do
    installed "$p" || missing="$missing $p"
done
optional=""
for p in $OPTIONAL; do
    installed "$p" || optional="$optional $p"
done
[ -z "$missing$optional" ] && finish

if [ "$(id -u)" -eq 0 ]; then
    SUDO=""
elif command -v sudo >/dev/null 2>&1 && { sudo -n true 2>/dev/null || [ -t 0 ]; }; then
    SUDO="sudo"
else
    echo "raylab: please run:  sudo apt-get install -y$missing$optional" >&2
    exit 1
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# Optional packages only where this distribution has them.
for p in $optional; do
    if apt-cache show "$p" >/dev/null 2>&1; then
        missing="$missing $p"
    else
        echo "raylab: $p is not packaged here; the copy in third_party/ serves" >&2
    fi
done
[ -z "$missing" ] && finish
echo "raylab: installing missing Debian packages:$missing" >&2
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing
finish
