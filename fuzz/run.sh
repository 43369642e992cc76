#!/bin/sh
# Builds the fuzz targets (fuzz/CMakeLists.txt: clang, libFuzzer, ASan, UBSan) into
# build/fuzz and runs each of them for FUZZ_SECONDS seconds (default 60), one after
# the other:  fuzz_scene, fuzz_obj, fuzz_ply  (or the targets named as arguments).
#
# Seeds: the lab's own scenes and small models, the malformed-input corpus
# (tests/malformed) and, where it exists, the small files of ../shared/models, copied
# into build/fuzz/corpus-<target>/, where libFuzzer also keeps what it finds.
# Findings go to build/fuzz/artifacts-<target>/; the exit status is 1 when a target
# left a crash, timeout or out-of-memory reproducer there (its path and the report
# are printed).
#
# Environment: FUZZ_SECONDS (60), FUZZ_CXX (clang++), FUZZ_JOBS (2, build jobs).
set -eu
cd "$(dirname "$0")/.."

seconds=${FUZZ_SECONDS:-60}
build=build/fuzz
max_len=65536
targets=${*:-fuzz_scene fuzz_obj fuzz_ply}

echo "fuzz: building into $build"
mkdir -p "$build"
cmake -S fuzz -B "$build" -DCMAKE_CXX_COMPILER="${FUZZ_CXX:-clang++}" >"$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "${FUZZ_JOBS:-2}"

# Stack traces with file names and lines.
for symbolizer in llvm-symbolizer /usr/lib/llvm-14/bin/llvm-symbolizer; do
    if command -v "$symbolizer" >/dev/null 2>&1; then
        ASAN_SYMBOLIZER_PATH=$(command -v "$symbolizer")
        export ASAN_SYMBOLIZER_PATH
        break
    fi
done
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export UBSAN_OPTIONS

# seed <corpus folder> <file>...: copies the files of at most max_len bytes.
seed() {
    dir=$1
    shift
    for f in "$@"; do
        [ -f "$f" ] || continue
        [ "$(wc -c <"$f")" -le "$max_len" ] || continue
        cp "$f" "$dir/seed-$(echo "$f" | tr '/ ' '__')"
    done
}

failed=""
for target in $targets; do
    corpus=$build/corpus-$target
    artifacts=$build/artifacts-$target
    log=$build/$target.log
    mkdir -p "$corpus"
    rm -rf "$artifacts"
    mkdir -p "$artifacts"
    case $target in
        fuzz_scene) seed "$corpus" scenes/*.cfg grader/scenes/*.cfg tests/malformed/*.cfg ;;
        fuzz_obj) seed "$corpus" models/*.obj tests/malformed/*.obj ../shared/models/*.obj \
                       ../shared/models/tinyobjloader-corpus/*.obj ;;
        fuzz_ply) seed "$corpus" models/*.ply tests/malformed/*.ply ../shared/models/*.ply ;;
        *) echo "fuzz: unknown target '$target'" >&2; exit 2 ;;
    esac

    echo "fuzz: $target for $seconds s ($(ls "$corpus" | wc -l) inputs in $corpus)"
    status=0
    "$build/$target" -max_total_time="$seconds" -max_len="$max_len" -rss_limit_mb=1024 -timeout=5 \
        -dict="fuzz/$target.dict" -artifact_prefix="$artifacts/" -print_final_stats=1 \
        "$corpus" >"$log" 2>&1 || status=$?
    grep -E '^#[0-9]+[[:space:]]+DONE' "$log" || echo "  (no DONE line; see $log)"
    grep -E '^stat::number_of_executed_units' "$log" || true

    found=$(ls "$artifacts")
    if [ "$status" -ne 0 ] || [ -n "$found" ]; then
        failed="$failed $target"
        echo "fuzz: $target FAILED (exit status $status)"
        for f in $found; do
            echo "  reproducer: $artifacts/$f   (rerun: $build/$target $artifacts/$f)"
        done
        # The sanitizer's or libFuzzer's report, with its stack.
        sed -n '/==[0-9]*==ERROR\|ERROR: libFuzzer\|runtime error\|mesh check failed/,$p' "$log" | head -n 80
    fi
done

if [ -n "$failed" ]; then
    echo "fuzz: findings in:$failed"
    exit 1
fi
echo "fuzz: no findings"
