Texture2D source : register(t0);
Texture2D depth : register(t1);

float4 main(float4 position : SV_Position) : SV_Target {
  float4 c = source.Load(int3(position.xy, 0));
  return float4(c.rgb * (1.0 - depth.Load(int3(position.xy, 0)).r), c.a);
}
