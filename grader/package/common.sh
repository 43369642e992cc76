# Shell functions the packages' entrypoints share (sourced; POSIX sh). They never write
# JSON themselves: every results file comes from raylab_grade's writers, and, where the
# grader cannot run at all, from the file those writers made when the package was packed
# (grader/package/failed/, written by tools/pack_grader_tree.sh).

# raylab_grader TREE: prints the raylab_grade to use for the grader tree TREE. A grader
# built into the container image (RAYLAB_PREBUILT, default /opt/raylab-grader: see
# grader/package/Dockerfile) is used when it was built from this very tree (the same
# PACKAGE-ID); else the tree's own build, made now when missing (minutes).
raylab_grader() {
    prebuilt=${RAYLAB_PREBUILT:-/opt/raylab-grader}
    if [ -x "$prebuilt/build/release/bin/raylab_grade" ] && [ -f "$prebuilt/PACKAGE-ID" ] &&
       cmp -s "$prebuilt/PACKAGE-ID" "$1/PACKAGE-ID"; then
        echo "$prebuilt/build/release/bin/raylab_grade"
        return 0
    fi
    if [ ! -x "$1/build/release/bin/raylab_grade" ]; then
        [ -d "$prebuilt" ] && echo "raylab: the grader in $prebuilt was built from another package; building this one" >&2
        sh "$1/grader/package/build_grader.sh" "$1" >&2 || return 1
    fi
    echo "$1/build/release/bin/raylab_grade"
}

# raylab_deadline TIMEOUT STARTED: the seconds a grading may take when the platform's box
# is TIMEOUT seconds long and the job started at STARTED (date +%s): what is left, less a
# margin of 5 s and 10 % of the box for starting the grader and handing back the results.
raylab_deadline() {
    left=$(( $1 - ($1 / 10) - 5 - ($(date +%s) - $2) ))
    [ "$left" -gt 0 ] && echo "$left" || echo 1
}

# raylab_grade_package GRADE TREE FORMAT SUBMISSION OUT DEADLINE LOG [raylab_grade options...]:
# grades SUBMISSION into OUT with GRADE (raylab_grader's answer; "" when there is none);
# the log goes to LOG. Should the grader fail, OUT still receives the format's results
# file: score 0 and the reason (raylab_grade --failed-with), or, where raylab_grade cannot
# even run, the one made when the package was packed. Prints the results file's path.
raylab_grade_package() {
    grade=$1 tree=$2 format=$3 submission=$4 out=$5 deadline=$6 log=$7
    shift 7
    case $format in
        autolab) file=autolab-output.txt ;;
        *)       file=results.json ;;
    esac
    rm -rf "$out"
    mkdir -p "$out"
    if [ -n "$grade" ] &&
       "$grade" --submission "$submission" --out "$out" --format "$format" --deadline "$deadline" \
                --quiet "$@" >>"$log" 2>&1 &&
       [ -f "$out/$file" ]; then
        echo "$out/$file"
        return 0
    fi
    echo "raylab: grading failed; the results say why" >>"$log"
    reason="$out.reason"
    tail -c 4000 "$log" >"$reason"
    mkdir -p "$out"
    if [ -n "$grade" ] && "$grade" --failed-with "$reason" --out "$out" --format "$format" "$@" >>"$log" 2>&1 &&
       [ -f "$out/$file" ]; then
        echo "$out/$file"
        return 0
    fi
    echo "raylab: raylab_grade cannot run; the results made when the package was packed stand in" >>"$log"
    cp "$tree/grader/package/failed/$format-$file" "$out/$file"
    echo "$out/$file"
}
