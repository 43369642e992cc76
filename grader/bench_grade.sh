#!/bin/sh
# Times graders side by side: each grades the same submissions in turn, RUNS times, and
# the phases are read from the times of the files each grading leaves in its work
# folder (RAYLAB_KEEP_WORK=1): the build ends when build/raytracer is written, the
# hidden tests end with their last report, the renders with their last image.
#
#   sh grader/bench_grade.sh [-n RUNS] [-s 'SUBMISSION ...'] NAME=RAYLAB_GRADE [NAME=RAYLAB_GRADE ...]
#
# e.g.  sh grader/bench_grade.sh -n 3 before=/tmp/base/build/bin/raylab_grade \
#                                     after=build/release/bin/raylab_grade
# The submissions (-s picks some): solution; endless_hit, the solution whose
# TriangleMesh::hit never returns; slow_static_init, the solution with a static
# initializer that sleeps 100 s. Prints one line per grading
# (wall-clock and CPU seconds of the grader and everything it started, the phases, the
# score) and then the medians per grader and submission. Never a test: times depend on
# the machine and its load.
set -eu
runs=3
subs="solution endless_hit slow_static_init"
while [ $# -gt 1 ]; do
    case $1 in
    -n) runs=$2 ;;
    -s) subs=$2 ;;
    *) break ;;
    esac
    shift 2
done
[ $# -gt 0 ] || { sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/bench-grade.XXXXXX")
trap 'rm -rf "$work"' EXIT
chmod 755 "$work" # each grading's TMPDIR is below it: the sandbox's user must reach it

# The submissions, made from the solution.
for s in solution endless_hit slow_static_init; do
    mkdir -p "$work/sub/$s"
    cp "$root"/solution/*.cpp "$work/sub/$s/"
done
sed -i 's|^\( *\)// BEGIN ASSIGNMENT TriangleMesh::hit$|&\n\1for (;;) {}|' "$work/sub/endless_hit/TriangleMesh.cpp"
printf '%s\n' '#include <chrono>' '#include <thread>' \
    'namespace { struct Slow { Slow() { std::this_thread::sleep_for(std::chrono::seconds(100)); } } slow; }' \
    >>"$work/sub/slow_static_init/Triangle.cpp"

# Seconds since the epoch of a file's last change, with fractions.
mtime() { stat -c %.Y "$1" 2>/dev/null || echo 0; }
newest() { # the latest change among the files given (0 when none)
    latest=0
    for f in "$@"; do
        [ -e "$f" ] || continue
        t=$(mtime "$f")
        latest=$(awk -v a="$latest" -v b="$t" 'BEGIN { print (b > a) ? b : a }')
    done
    echo "$latest"
}

printf '%-8s %-17s %7s %7s %7s %7s %7s %7s\n' grader submission wall cpu build tests renders score
: >"$work/lines"
i=0
while [ "$i" -lt "$runs" ]; do
    i=$((i + 1))
    for s in $subs; do
        for pair in "$@"; do
            name=${pair%%=*}
            grade=${pair#*=}
            out="$work/out/$name-$s-$i"
            tmp="$work/tmp/$name-$s-$i"
            mkdir -p "$tmp"
            start=$(date +%s.%N)
            /usr/bin/time -f '%e %U %S' -o "$work/time" env RAYLAB_KEEP_WORK=1 TMPDIR="$tmp" \
                "$grade" --submission "$work/sub/$s" --out "$out" --quiet >"$work/log" 2>&1 || cat "$work/log" >&2
            w=$(ls -d "$tmp"/raylab-grade-* 2>/dev/null | head -n 1)
            built=$(mtime "$w/build/raytracer")
            tested=$(newest "$w"/hidden-*.json "$w"/grader/hidden-*.json)
            rendered=$(newest "$w"/render/*/image.png "$w"/render/*/preview.png)
            score=$(sed -n 's/^ *"score": \([0-9.]*\),*$/\1/p' "$out/results.json" | head -n 1)
            read -r wall user sys <"$work/time"
            awk -v g="$name" -v s="$s" -v st="$start" -v b="$built" -v t="$tested" -v r="$rendered" \
                -v wall="$wall" -v cpu="$(awk -v u="$user" -v y="$sys" 'BEGIN { print u + y }')" \
                -v sc="${score:--}" 'BEGIN {
                    build = b > 0 ? b - st : -1
                    tests = (t > 0 && b > 0) ? t - b : -1
                    renders = (r > 0 && b > 0) ? r - b : -1
                    printf "%-8s %-17s %7.1f %7.1f %7.1f %7.1f %7.1f %7s\n", g, s, wall, cpu, build, tests, renders, sc
                }' | tee -a "$work/lines"
            rm -rf "$tmp"
        done
    done
done

echo
echo "medians over $runs run(s) (seconds; tests and renders counted from the end of the build):"
printf '%-8s %-17s %7s %7s %7s %7s %7s\n' grader submission wall cpu build tests renders
for pair in "$@"; do
    name=${pair%%=*}
    for s in $subs; do
        grep "^$name  *$s " "$work/lines" | awk -v g="$name" -v s="$s" '
            { for (c = 3; c <= 7; c++) v[c, NR] = $c; n = NR }
            END {
                printf "%-8s %-17s", g, s
                for (c = 3; c <= 7; c++) {
                    for (i = 1; i <= n; i++) a[i] = v[c, i]
                    for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { x = a[i]; a[i] = a[j]; a[j] = x }
                    printf " %7.1f", (n % 2) ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
                }
                printf "\n"
            }'
    done
done
