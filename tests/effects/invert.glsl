#version 450
// The binding convention in GLSL: the cbuffer at binding 0, texture N at 1 + N.
layout(binding = 0, std140) uniform Params { float amount; };
layout(binding = 1) uniform sampler2D source;
layout(location = 0) out vec4 color;

void main() {
  vec4 c = texelFetch(source, ivec2(gl_FragCoord.xy), 0);
  color = vec4(mix(c.rgb, 1.0 - c.rgb, amount), c.a);
}
