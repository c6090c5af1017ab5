// See grow.pfx. The state is RGBA8, so r = n/255 exactly and n + 1 rounds back to n + 1.
cbuffer Params : register(b0) {
  int limit;
};

Texture2D source : register(t0);
Texture2D other : register(t1);

float4 grow(float4 position : SV_Position) : SV_Target {
  const float4 c = source.Load(int3(position.xy, 0));
  const float cap = float(min(limit, int(position.x))) / 255.0;
  return float4(min(c.r + 1.0 / 255.0, cap), c.g, c.b, c.a);
}

float4 copy(float4 position : SV_Position) : SV_Target {
  return source.Load(int3(position.xy, 0));
}

// grow_shared: red from the repeated pass, green/blue/alpha from the pass between.
float4 pick(float4 position : SV_Position) : SV_Target {
  const int3 p = int3(position.xy, 0);
  const float4 o = other.Load(p);
  return float4(source.Load(p).r, o.g, o.b, o.a);
}
