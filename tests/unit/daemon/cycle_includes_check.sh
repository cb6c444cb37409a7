#!/usr/bin/env bash
# daemon/cycle is the RT cycle: it may reach rt/, control/, drivers/, its own folder, Eigen and
# the C++ standard library, and nothing else. Two checks:
#  1. every #include written in daemon/cycle names an allowed header;
#  2. the compiler's own list of every header each daemon/cycle source reaches (-M, transitively)
#     holds no spdlog, fmt, Fast DDS, yaml-cpp, nlohmann-json, config/, dds/ or service header.
# Usage: cycle_includes_check.sh <source root> <c++ compiler> <Eigen include dir>
set -euo pipefail
src=$1 cxx=$2 eigen=$3
cycle="$src/daemon/cycle"
fail=0

while IFS= read -r line; do
  file=${line%%:*}
  header=$(sed -E 's/^[^#]*#include *[<"]([^>"]+)[>"].*/\1/' <<<"${line#*:}")
  case "$header" in
    rt/* | control/* | drivers/* | daemon/cycle/* | Eigen/*) ;;
    */* | *.h | *.hpp)
      echo "cycle_includes: ${file#"$src"/} includes <$header>, outside rt/, control/, drivers/, daemon/cycle/" >&2
      fail=1
      ;;
    *) ;;  # a standard header: <array>, <cmath>, ...
  esac
done < <(grep -H '^[[:space:]]*#[[:space:]]*include' "$cycle"/*.hpp "$cycle"/*.cpp)

forbidden='/(spdlog|fmt|fastdds|fastrtps|fastcdr|yaml-cpp|nlohmann)/|/config/[^/]*$|/dds/[^/]*$|/daemon/(assembly|service)/'
for f in "$cycle"/*.cpp; do
  reached=$("$cxx" -std=c++20 -M -I"$src" -isystem "$eigen" "$f" | tr ' \\' '\n\n' | sed '/^$/d')
  bad=$(grep -E "$forbidden" <<<"$reached" || true)
  if [ -n "$bad" ]; then
    echo "cycle_includes: ${f#"$src"/} reaches:" >&2
    sed 's/^/  /' <<<"$bad" >&2
    fail=1
  fi
done

[ "$fail" = 0 ] && echo "cycle_includes: daemon/cycle reaches rt/, control/, drivers/, Eigen and the standard library only"
exit "$fail"
