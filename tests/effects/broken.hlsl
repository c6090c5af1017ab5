// Line 7 uses an undeclared identifier (column 24).
Texture2D source : register(t0);
SamplerState smp : register(s0);

float4 main(float4 position : SV_Position, float2 uv : TEXCOORD0) : SV_Target {
  float4 c = source.Load(int3(position.xy, 0));
  return c * float4(1, undeclared_gain, 1, 1);
}
