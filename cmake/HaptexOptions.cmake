# Per-target compile settings: warnings and sanitizers. Call haptex_target_defaults(<target>).
function(haptex_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -Wnon-virtual-dtor)
  if(HAPTEX_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  haptex_target_sanitize(${target})
endfunction()

function(haptex_target_sanitize target)
  if(HAPTEX_SANITIZE)
    string(REPLACE ";" "," _san "${HAPTEX_SANITIZE}")
    target_compile_options(${target} PRIVATE -fsanitize=${_san} -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${_san})
  endif()
endfunction()
