# Every regolith target builds warning-clean with these flags.
add_library(regolith_warnings INTERFACE)
target_compile_options(regolith_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion-null)
