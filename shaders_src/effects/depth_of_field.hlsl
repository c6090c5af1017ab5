// Depth of field (catalogue §8), scene-referred: scene:depth .r = linear
// view depth z (docs/architecture.md; 0, negative or non-finite = background).
// coc:       c = saturate((|z − focus| − range/2) / transition), 1 for the
//            background (it is far). c = 0 is sharp, 1 fully blurred.
// composite: out = s + c·(b − s), s the input, b its Gaussian blur (the
//            .pfx: gaussian_blur's passes, optionally at 1/downsample with the
//            shared box down / bilinear up). c = 0 gives s exactly.
// A blend, not a scatter: a sharp foreground object in front of a blurred
// background keeps a halo of background blur at its silhouette, and a blurred
// foreground does not spill over sharp background (the classic cost-level
// trade; a gather by CoC would fix both).
cbuffer Params : register(b0) {
  float focus;
  float range;
  float transition;
};

Texture2D source : register(t0);
Texture2D blurred : register(t1);
Texture2D cocTexture : register(t2);

float4 coc(float4 position : SV_Position) : SV_Target {
  const float z = source.Load(int3(int2(position.xy), 0)).r;
  const bool background = !(z > 0.0) || isinf(z) || isnan(z);
  precise float d = (abs(z - focus) - 0.5 * range) / transition;
  const float c = background ? 1.0 : saturate(d);
  return float4(c, 0.0, 0.0, 1.0);
}

float4 composite(float4 position : SV_Position) : SV_Target {
  const int3 p = int3(int2(position.xy), 0);
  const float4 s = source.Load(p);
  const float4 b = blurred.Load(p);
  const float c = cocTexture.Load(p).r;
  precise float4 result = s + c * (b - s);
  return result;
}
