# Warning flags for dqanim's own targets (never for third-party code).
function(dqanim_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(DQANIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
