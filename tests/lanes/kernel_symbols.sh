#!/usr/bin/env bash
# The lane kernel objects compiled for AVX2 and AVX-512 (core/lanes/pack_kernel_<isa>.cpp)
# may export only symbols of their own ISA namespace: an inline function or
# template instantiation they exported (from Eigen or the standard library,
# say) could be the copy the linker keeps for the whole program, and would
# then run AVX-512 code on a CPU without it. Arguments: sixdof_core's objects.
set -euo pipefail
# ctest passes $<TARGET_OBJECTS> as one ;-separated argument.
objects=()
for arg in "$@"; do
  IFS=';' read -r -a parts <<< "$arg"
  objects+=("${parts[@]}")
done
status=0
checked=0
for obj in "${objects[@]}"; do
  case "$obj" in
    *pack_kernel_sse2.cpp.o) isa=isa_sse2 ;;
    *pack_kernel_avx2.cpp.o) isa=isa_avx2 ;;
    *pack_kernel_avx512.cpp.o) isa=isa_avx512 ;;
    *) continue ;;
  esac
  checked=$((checked + 1))
  # Defined, external C++ symbols (demangled names with a scope) outside the
  # ISA namespace; typeinfo objects (UBSan's -fsanitize=function emits them
  # for function types) are data, not code, and are allowed.
  bad=$(nm -C --defined-only --extern-only "$obj" | awk '{ $1 = ""; $2 = ""; print }' | grep '::' |
        grep -v "sixdof::lanes::$isa::" | grep -v '^ *typeinfo' || true)
  if [ -n "$bad" ]; then
    echo "$obj exports symbols outside sixdof::lanes::$isa:"
    echo "$bad"
    status=1
  fi
done
if [ "$checked" -ne 3 ]; then
  echo "expected the three lane kernel objects, found $checked"
  status=1
fi
[ "$status" -eq 0 ] && echo "the three lane kernel objects export only their ISA namespace"
exit "$status"
