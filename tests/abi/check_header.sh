#!/bin/sh
# One public header, alone (and twice, for its include guard), must compile
# warning-free as C99 -pedantic or as C++11 -pedantic.
# usage: check_header.sh c|c++ COMPILER INCLUDE_DIR HEADER
set -eu
lang=$1 compiler=$2 inc=$3 header=$4
case $lang in
  c)   flags="-x c -std=c99 -pedantic -Werror -Wall -Wextra -Wstrict-prototypes -Wundef" ;;
  c++) flags="-x c++ -std=c++11 -pedantic -Werror -Wall -Wextra -Wundef" ;;
  *) echo "check_header: unknown language $lang" >&2; exit 2 ;;
esac
# shellcheck disable=SC2086
printf '#include <fcg/%s>\n#include <fcg/%s>\nint main(void) { return 0; }\n' "$header" "$header" \
  | "$compiler" $flags -I "$inc" -fsyntax-only -
echo "check_header: <fcg/$header> compiles alone as $lang"
