// Two entry points: `down` averages 2×2 by one bilinear fetch at the shared
// corner; `up` samples the smaller input bilinearly at the pixel centre.
Texture2D source : register(t0);
SamplerState pfx_sampler : register(s0);

float4 down(float2 uv : TEXCOORD0) : SV_Target {
  return source.SampleLevel(pfx_sampler, uv, 0);
}

float4 up(float2 uv : TEXCOORD0) : SV_Target {
  return source.SampleLevel(pfx_sampler, uv, 0);
}
