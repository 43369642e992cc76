#!/bin/sh
# Checks that every C++ file of the lab is formatted by the lab's .clang-format, and
# names each file that is not, with the first lines clang-format would change.
#   sh tools/check_format.sh [--fix] [tree]   (default: the current folder)
# --fix formats the files in place instead. Needs clang-format 14 (Debian 12 and
# Ubuntu 22.04's version: other versions format some constructs differently); without
# it the check is skipped (exit 77) and says so.
set -eu
fix=0
[ "${1:-}" = "--fix" ] && { fix=1; shift; }
tree=${1:-.}
cd "$tree"

cf=""
for c in clang-format-14 clang-format; do
    if command -v "$c" >/dev/null 2>&1 && "$c" --version | grep -q 'version 14\.'; then cf=$c; break; fi
done
if [ -z "$cf" ]; then
    echo "format: SKIPPED: clang-format 14 is not installed (sh tools/install-deps.sh installs it)" >&2
    exit 77
fi

# The lab's own C++ files: what git tracks where there is git, else every .cpp/.h
# outside build folders and third_party/.
if [ -d .git ] && command -v git >/dev/null 2>&1; then
    files=$(git ls-files '*.cpp' '*.h')
else
    files=$(find . \( -path ./build -o -path ./third_party -o -path ./dist -o -path ./out \) -prune -o \
        \( -name '*.cpp' -o -name '*.h' \) -type f -print | sed 's|^\./||' | sort)
fi
[ -n "$files" ] || { echo "format: no C++ files found in $tree" >&2; exit 2; }

if [ "$fix" = 1 ]; then
    echo "$files" | while IFS= read -r f; do "$cf" -i "$f"; done
    echo "format: formatted $(echo "$files" | wc -l) files"
    exit 0
fi

count=$(printf '%s\n' "$files" | wc -l)
# One clang-format for every file first (fast); only when it finds something, file by
# file, to name each one.
if printf '%s\n' "$files" | tr '\n' '\0' | xargs -0 "$cf" --dry-run --Werror >/dev/null 2>&1; then
    echo "format: all $count C++ files are formatted"
    exit 0
fi
bad=0
while IFS= read -r f; do
    if ! "$cf" --dry-run --Werror "$f" >/dev/null 2>&1; then
        bad=$((bad + 1))
        echo "format: $f is not formatted as .clang-format says; the first changes:" >&2
        "$cf" "$f" | diff -u "$f" - | sed -n '3,14p' | sed 's/^/    /' >&2
    fi
done <<FILES
$files
FILES
if [ "$bad" -gt 0 ]; then
    echo "format: $bad of $count files need formatting: sh tools/check_format.sh --fix" >&2
    exit 1
fi
echo "format: all $count C++ files are formatted"
