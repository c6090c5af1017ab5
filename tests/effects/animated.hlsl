cbuffer Params : register(b0) {
  float pfx_time;
};
Texture2D source : register(t0);

float4 main(float4 position : SV_Position) : SV_Target {
  float4 c = source.Load(int3(position.xy, 0));
  return float4(c.rgb * (0.5 + 0.5 * frac(pfx_time)), c.a);
}
