// One texel of the input (its top-left corner): the draw depends on the
// whole texture the measured chain wrote, and costs one fragment.
Texture2D source : register(t0);
SamplerState source_sampler : register(s0);

float4 main(float4 position : SV_Position) : SV_Target {
  return source.Load(int3(0, 0, 0));
}
