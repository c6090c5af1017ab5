// Recursive motion blur (catalogue §4b). Per channel, with c the current
// frame and h what `history` wrote last frame (rgba32f, so no 8-bit rounding
// can hold a ghost up):
//   h' = c + a·(h − c), then h' = c where |h' − c| <= snap.
// On a black frame h' = a·h: it shrinks by a each frame and is exactly 0 once
// a^n·h <= snap, i.e. within ceil(log(snap / h) / log(a)) frames (≤ 80 for
// h = 65504, a = 0.8, snap = 2^-10). Before the first frame, and where the
// history is NaN or ±Inf (a non-finite input pixel), h = c: a bad pixel
// lasts one frame, never longer. `show` copies the history to the output.
cbuffer Params : register(b0) {
  float persistence;
  float snap;
  float pfx_history_valid;
};

Texture2D source : register(t0);
Texture2D history : register(t1);

float mixChannel(float c, float h) {
  const float hh = (isnan(h) || isinf(h)) ? c : h;
  precise float m = c + persistence * (hh - c);
  return abs(m - c) <= snap ? c : m;
}

float4 blend(float4 position : SV_Position) : SV_Target {
  const int3 p = int3(int2(position.xy), 0);
  const float4 c = source.Load(p);
  if (pfx_history_valid < 0.5) return c;
  const float4 h = history.Load(p);
  return float4(mixChannel(c.r, h.r), mixChannel(c.g, h.g), mixChannel(c.b, h.b), mixChannel(c.a, h.a));
}

float4 show(float4 position : SV_Position) : SV_Target {
  return source.Load(int3(int2(position.xy), 0));
}
