# Reads tools/package-files.txt (its format is described there). Source it, then:
#   package_files SECTION       prints "SOURCE DEST" for each file or folder the package carries
#   package_excluded SECTION    prints each DEST the package leaves out
#   package_copy SECTION STAGE  copies the package's files into the folder STAGE
# A malformed line stops with "tools/package-files.txt:LINE: error: ..." on stderr.
# The functions' own variables start with _pf_ (sh has no local variables).
PACKAGE_LIST=${PACKAGE_LIST:-tools/package-files.txt}

# _package_lines SECTION: the lines of SECTION, as "LINE KIND SOURCE DEST" (KIND: copy, drop).
_package_lines() {
    awk -v want="$1" -v list="$PACKAGE_LIST" '
        function fail(msg) { printf "%s:%d: error: %s\n", list, NR, msg > "/dev/stderr"; bad = 1; exit 1 }
        { sub(/\r$/, "") }
        /^[ \t]*(#|$)/ { next }
        /^\[[A-Za-z0-9_-]+\]$/ { section = substr($0, 2, length($0) - 2); seen[section] = 1; next }
        section != want { next }
        NF == 1 && $1 ~ /^!/ { print NR, "drop", "-", substr($1, 2); next }
        NF == 1 { print NR, "copy", $1, $1; next }
        NF == 3 && $2 == "->" { print NR, "copy", $1, $3; next }
        { fail("expected PATH, PATH -> DEST or !DEST, found: " $0) }
        END { if (!bad && !(want in seen)) { printf "%s: error: no section [%s]\n", list, want > "/dev/stderr"; exit 1 } }
    ' "$PACKAGE_LIST"
}

package_files() {
    _pf_lines=$(_package_lines "$1") || return 1
    printf '%s\n' "$_pf_lines" | while read -r _pf_line _pf_kind _pf_src _pf_dest; do
        [ "$_pf_kind" = copy ] || continue
        [ -e "$_pf_src" ] || { echo "$PACKAGE_LIST:$_pf_line: error: $_pf_src does not exist" >&2; exit 1; }
        echo "$_pf_src $_pf_dest"
    done
}

package_excluded() {
    _pf_lines=$(_package_lines "$1") || return 1
    printf '%s\n' "$_pf_lines" | awk '$2 == "drop" { print $4 }'
}

package_copy() {
    _pf_files=$(package_files "$1") || return 1
    _pf_drop=$(package_excluded "$1") || return 1
    printf '%s\n' "$_pf_files" | while read -r _pf_src _pf_dest; do
        mkdir -p "$2/$(dirname "$_pf_dest")" && cp -R "$_pf_src" "$2/$_pf_dest" || exit 1
    done || return 1
    for _pf_dest in $_pf_drop; do
        rm -rf "${2:?}/$_pf_dest"
    done
    find "$2" -name '__pycache__' -prune -exec rm -rf {} +
}
