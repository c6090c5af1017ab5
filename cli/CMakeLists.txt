# The postfx command-line tool: apply a chain to an image file on either
# backend, list the effects.
# Devices come from postfx::headless (support/), which has whichever backends
# this build has.
add_executable(postfx main.cpp cli_args.cpp)
target_link_libraries(postfx PRIVATE postfx::core postfx::support postfx::headless)
postfx_warnings(postfx)
