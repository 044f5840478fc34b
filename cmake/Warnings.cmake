# Warning and sanitizer flags shared by every Lodestone target (applied through an interface library
# so third-party code found by find_package is not affected).
add_library(lodestone_flags INTERFACE)
target_compile_options(lodestone_flags INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports impossible memcpy overlaps inside std::string at -O3 (GCC bug 105329), which
# -Werror would turn into a failed build; the check is kept on other compilers.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(lodestone_flags INTERFACE -Wno-restrict)
endif()
if(LODESTONE_WERROR)
  target_compile_options(lodestone_flags INTERFACE -Werror)
endif()
if(LODESTONE_SANITIZE)
  target_compile_options(lodestone_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(lodestone_flags INTERFACE -fsanitize=address,undefined)
  # The sanitizers' instrumentation makes GCC 12 report std::optional<Eigen::...> copies as "maybe
  # uninitialized" (false positives the normal build does not show); ASan itself checks for real ones.
  target_compile_options(lodestone_flags INTERFACE -Wno-maybe-uninitialized)
endif()
