#version 450
// out = m * c, m the parameter's matrix (m[row][col] of the maths; GLSL's
// m[col][row] indexing is the runtime's concern).
layout(binding = 0, std140) uniform Params { mat4 m; };
layout(binding = 1) uniform sampler2D source;
layout(location = 0) out vec4 color;

void main() { color = m * texelFetch(source, ivec2(gl_FragCoord.xy), 0); }
