# Project-wide warnings, applied per target with rummage_set_warnings(target).
function(rummage_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
endfunction()
