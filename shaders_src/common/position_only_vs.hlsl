// The full-screen triangle of fullscreen_vs.hlsl for passes whose fragment
// shader reads only SV_Position (no TEXCOORD0 written that nobody reads).
float4 main(uint id : SV_VertexID) : SV_Position {
  float2 p = float2((id << 1) & 2, id & 2);
  return float4(p * 2.0 - 1.0, 0.0, 1.0);
}
