# Instruction set and floating-point contraction. Results are to be bitwise the
# same on every build, so no fused multiply-add is ever emitted
# (-ffp-contract=off; GCC would otherwise fuse a*b+c wherever the target has
# FMA, as on aarch64 or with -march=native). AVX2 without FMA keeps the same
# bits as plain x86-64 and is about 4% faster on the peer cases (docs/benchmarks.md).
# REGOLITH_AVX2: AUTO (on when the build machine has AVX2: a source build runs
# where it is built), ON, or OFF (binaries for any x86-64).
set(REGOLITH_AVX2 AUTO CACHE STRING "Compile for AVX2 without FMA: AUTO, ON or OFF")
set_property(CACHE REGOLITH_AVX2 PROPERTY STRINGS AUTO ON OFF)
add_compile_options(-ffp-contract=off)

set(regolith_avx2 OFF)
if(REGOLITH_AVX2 STREQUAL "AUTO")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT CMAKE_CROSSCOMPILING)
    include(CheckCXXSourceRuns)
    set(CMAKE_REQUIRED_FLAGS -mavx2)
    check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" REGOLITH_HOST_HAS_AVX2)
    unset(CMAKE_REQUIRED_FLAGS)
    set(regolith_avx2 ${REGOLITH_HOST_HAS_AVX2})
  endif()
elseif(REGOLITH_AVX2)
  set(regolith_avx2 ON)
endif()
if(regolith_avx2)
  add_compile_options(-mavx2 -mno-fma)
endif()
message(STATUS "regolith: AVX2 (without FMA) ${regolith_avx2}")
