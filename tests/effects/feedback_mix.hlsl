cbuffer Params : register(b0) {
  float pfx_history_valid;
};
Texture2D source : register(t0);
Texture2D previous : register(t1);

float4 main(float4 position : SV_Position) : SV_Target {
  float4 c = source.Load(int3(position.xy, 0));
  float4 p = previous.Load(int3(position.xy, 0));
  return pfx_history_valid > 0.5 ? 0.5 * (c + p) : c;
}
