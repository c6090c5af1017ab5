Texture2D source : register(t0);
SamplerState smp : register(s0);

float4 main(float4 position : SV_Position, float2 uv : TEXCOORD0) : SV_Target {
  return source.Load(int3(position.xy, 0));
}
