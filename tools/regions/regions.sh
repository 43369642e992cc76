# Sourced by the lab's sh scripts that read assignment regions: regions_tool ROOT WORK
# sets REGIONS to a raylab_regions command: $REGIONS_BIN when set (a built one, as CTest
# passes it), otherwise one compiled into WORK with ${CXX:-c++}. Returns 1 when it
# cannot compile one.
regions_tool() {
    if [ -n "${REGIONS_BIN:-}" ]; then
        REGIONS=$REGIONS_BIN
        return 0
    fi
    REGIONS=$2/raylab_regions
    ${CXX:-c++} -std=c++17 -O1 -I"$1/student/framework" -o "$REGIONS" "$1/tools/regions/Regions.cpp" \
        "$1/tools/regions/regions_main.cpp" "$1/student/framework/core/AtomicWrite.cpp" \
        "$1/student/framework/core/Platform.cpp" || {
        echo "cannot compile $1/tools/regions" >&2
        return 1
    }
}
