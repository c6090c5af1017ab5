// The one vertex shader of every postfx pass: a full-screen triangle from
// SV_VertexID (draw 3 vertices, no vertex buffer). TEXCOORD0 (0,0) lands on
// memory row 0, column 0 of the target on every backend: clip-space y = -1 is
// the first memory row in Vulkan and, through an FBO, in OpenGL too.
struct VSOut {
  float4 position : SV_Position;
  float2 uv : TEXCOORD0;
};

VSOut main(uint id : SV_VertexID) {
  VSOut o;
  float2 p = float2((id << 1) & 2, id & 2);  // (0,0) (2,0) (0,2)
  o.uv = p;
  o.position = float4(p * 2.0 - 1.0, 0.0, 1.0);
  return o;
}

