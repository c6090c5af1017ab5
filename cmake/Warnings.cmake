# postfx_warnings(target): the project's warning set, PRIVATE so consumers of
# the installed library never inherit it.
function(postfx_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wno-missing-field-initializers)
endfunction()
