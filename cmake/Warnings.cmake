# Warning and sanitizer flags shared by every Lodestone target (applied through an interface library
# so third-party code found by find_package is not affected).
add_library(lodestone_flags INTERFACE)
target_compile_options(lodestone_flags INTERFACE -Wall -Wextra -Wpedantic)
if(LODESTONE_WERROR)
  target_compile_options(lodestone_flags INTERFACE -Werror)
endif()
if(LODESTONE_SANITIZE)
  target_compile_options(lodestone_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(lodestone_flags INTERFACE -fsanitize=address,undefined)
endif()
