#!/usr/bin/env bash
# scripts/check_layers (DESIGN §2) on the real tree (clean) and on small planted trees: an upward include, a pure
# core including a Fast DDS header, a pure core including a generated IDL header — each must fail, naming it.
# usage: check_layers_test.sh SOURCE_DIR
set -u
src=$1
check="$src/scripts/check_layers"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
"$check" --root "$src" >"$tmp/out" || { echo "the tree itself violates the layering:"; cat "$tmp/out"; fail=1; }

plant() {  # plant NAME FILE LINE EXPECT: a one-file tree with LINE in FILE must fail with EXPECT in the report
  local name=$1 file=$2 line=$3 expect=$4 root="$tmp/$1"
  mkdir -p "$root/$(dirname "$file")" "$root/spacecraft/nav"
  : >"$root/spacecraft/nav/ekf.hpp"
  printf '#pragma once\n%s\n' "$line" >"$root/$file"
  if "$check" --root "$root" >"$tmp/$name.out"; then
    echo "$name: check_layers passed a tree with '$line' in $file"; fail=1
  elif ! grep -qF "$expect" "$tmp/$name.out"; then
    echo "$name: report does not say '$expect':"; cat "$tmp/$name.out"; fail=1
  fi
}
plant upward astro/types.hpp '#include "spacecraft/nav/ekf.hpp"' \
  "astro/types.hpp:2: astro includes spacecraft/nav/ekf.hpp of spacecraft/nav, which is not below it"
plant vendor ground/policy/slots.hpp '#include <fastdds/dds/core/Entity.hpp>' \
  "pure core ground/policy includes DDS header fastdds/dds/core/Entity.hpp"
plant generated spacecraft/core/flight_core.hpp '#include "tm.h"' "pure core spacecraft/core includes DDS header tm.h"
plant bus services/world/core/world_core.hpp '#include "services/bus/endpoint.hpp"' \
  "pure core services/world/core includes DDS header services/bus/endpoint.hpp"
# DESIGN §2 shows the table; it must be the check's own.
if ! diff <("$check" --table) <(sed -n '/^| layer | uses directly/,/^$/p' "$src/DESIGN.md" | sed '/^$/d') >"$tmp/table.diff"; then
  echo "DESIGN.md §2's layer table differs from scripts/check_layers --table:"; cat "$tmp/table.diff"; fail=1
fi
[ $fail -eq 0 ] && echo "check_layers: clean tree passes, 4 planted violations caught, DESIGN §2 table current"
exit $fail
