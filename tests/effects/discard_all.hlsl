// Discards every fragment: the pass leaves its target as it was.
Texture2D source : register(t0);

float4 main(float4 position : SV_Position) : SV_Target {
  if (source.Load(int3(position.xy, 0)).a >= -1.0) discard;  // always, without the compiler knowing
  return float4(1, 0, 1, 1);
}
