// out = gain · mul(m, c), m declared row_major.
cbuffer Params : register(b0) {
  row_major float4x4 m;
  float gain;
};
Texture2D source : register(t0);

float4 main(float4 position : SV_Position) : SV_Target {
  return gain * mul(m, source.Load(int3(position.xy, 0)));
}
