// Accumulation motion blur (catalogue §4a). A ring of the last three input
// frames, built from copies the chain keeps one frame (previous:<pass>):
// frame1 = this frame's input, frame2 = last frame's frame1, frame3 = last
// frame's frame2; so combine reads the inputs of t-1, t-2, t-3 as
// previous:frame1/2/3. `age` counts the frames seen (0, 1, 2, 3, capped), so
// the frames that do not exist yet get no weight:
//   out = Σ_{k=0..n} d^k · in(t-k) / Σ_{k=0..n} d^k,   n = min(age, 3), d = decay
// (0^0 = 1: decay 0 is the current frame exactly). The first frame is the
// input exactly. Copies are in the chain's intermediate format (rgba16f).
cbuffer Params : register(b0) {
  float decay;
  float pfx_history_valid;
};

Texture2D source : register(t0);
Texture2D older1 : register(t1);
Texture2D older2 : register(t2);
Texture2D older3 : register(t3);
Texture2D ageTexture : register(t4);

float4 age(float4 position : SV_Position) : SV_Target {
  // t1 here is previous:age (the age pass reads input at t0 only for its size).
  const float previous = pfx_history_valid > 0.5 ? older1.Load(int3(0, 0, 0)).r : -1.0;
  return float4(min(previous + 1.0, 3.0), 0.0, 0.0, 1.0);
}

float4 copy(float4 position : SV_Position) : SV_Target {
  return source.Load(int3(int2(position.xy), 0));
}

float4 combine(float4 position : SV_Position) : SV_Target {
  const int3 p = int3(int2(position.xy), 0);
  const float n = ageTexture.Load(int3(0, 0, 0)).r;
  const float w1 = n >= 1.0 ? decay : 0.0;
  const float w2 = n >= 2.0 ? decay * decay : 0.0;
  const float w3 = n >= 3.0 ? decay * decay * decay : 0.0;
  precise float4 sum = source.Load(p) + w1 * older1.Load(p) + w2 * older2.Load(p) + w3 * older3.Load(p);
  precise float total = 1.0 + w1 + w2 + w3;
  return sum / total;
}
