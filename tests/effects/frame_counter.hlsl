cbuffer Params : register(b0) {
  float pfx_history_valid;
};
Texture2D source : register(t0);
Texture2D state : register(t1);

float4 count(float4 position : SV_Position) : SV_Target {
  float previous = pfx_history_valid > 0.5 ? state.Load(int3(0, 0, 0)).r : 0.0;
  return float4(previous + 0.25, 0, 0, 1);
}

float4 show(float4 position : SV_Position) : SV_Target {
  float n = state.Load(int3(0, 0, 0)).r;
  return float4(n, n, n, 1);
}
