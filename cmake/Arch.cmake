# Instruction set and floating-point contraction. Results are to be bitwise the
# same on every build, so no fused multiply-add is ever emitted
# (-ffp-contract=off; GCC would otherwise fuse a*b+c wherever the target has
# FMA, as on aarch64 or with -march=native). AVX2 without FMA keeps the same
# bits as plain x86-64 and is about 4% faster on the peer cases (docs/benchmark-history.md, eighth round).
# REGOLITH_AVX2: AUTO (on when the build machine has AVX2: a source build runs
# where it is built), ON, or OFF (binaries for any x86-64).
# Eigen aligns fixed-size objects (Quaterniond, Vector4d) to the widest vector
# the compiler may use, so code built with and without AVX would disagree on
# the layout of every struct holding one. Pinning the alignment to 16 bytes
# keeps that layout the same for this build and for every program that embeds
# it (the exported targets carry the definition, cmake/Install.cmake), whatever
# their flags; Eigen then uses 16-byte packets for fixed-size objects, as a
# plain x86-64 build does.
set(REGOLITH_EIGEN_ABI EIGEN_MAX_ALIGN_BYTES=16)
add_compile_definitions(${REGOLITH_EIGEN_ABI})

set(REGOLITH_AVX2 AUTO CACHE STRING "Compile for AVX2 without FMA: AUTO, ON or OFF")
set_property(CACHE REGOLITH_AVX2 PROPERTY STRINGS AUTO ON OFF)
add_compile_options(-ffp-contract=off)
# The batched pair pass (kernels/pair_force_batch.hpp) is vectorised only if
# GCC may run square roots unguarded (-fno-math-errno: no errno; a negative
# argument gives NaN either way) and compute both sides of a select
# (-fno-trapping-math: no floating-point traps, which nothing here enables).
# Neither changes a value, so the bits are those of a build without them.
add_compile_options(-fno-math-errno -fno-trapping-math)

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
# REGOLITH_NATIVE=ON compiles for the build machine's whole instruction set
# (-march=native: AVX-512 where it has it, which covers AVX2), contraction
# still off. The binary then runs only on machines like the build machine.
# B1's and B2's state hashes are a default build's, and the step is 2-10%
# faster on the development machine (docs/benchmark-history.md, twenty-fourth
# round). Eigen's own vectorised products (3x3 matrix times vector) may fuse
# multiply-adds there, so code that calls them may differ in the last bits;
# the step's rotations are written in scalars.
option(REGOLITH_NATIVE "Compile for the build machine's instruction set (contraction still off)" OFF)
if(REGOLITH_NATIVE)
  add_compile_options(-march=native)
  set(regolith_avx2 OFF)
endif()
message(STATUS "regolith: built for this machine (-march=native) ${REGOLITH_NATIVE}")
if(regolith_avx2)
  add_compile_options(-mavx2 -mno-fma)
endif()
message(STATUS "regolith: AVX2 (without FMA) ${regolith_avx2}")
