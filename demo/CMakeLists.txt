# The demo's default input: an image the project generates itself (no shipped
# assets). tools/demo.sh renders it and runs the CLI on it.
add_executable(postfx-default-image default_image.cpp)
target_link_libraries(postfx-default-image PRIVATE postfx::support)
postfx_warnings(postfx-default-image)
