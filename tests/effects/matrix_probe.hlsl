// out = mul(m, c): m as the parameter gives it, m[row][col], with HLSL's
// default (column_major) packing.
#ifndef PFX_FUSED
cbuffer Params : register(b0) {
  float4x4 m;
};
Texture2D source : register(t0);
#endif

float4 matrix_probe_pixel(float4 c) { return mul(m, c); }

#ifndef PFX_FUSED
float4 main(float4 position : SV_Position) : SV_Target {
  return matrix_probe_pixel(source.Load(int3(position.xy, 0)));
}
#endif
