// The demo's scene shader: one HLSL source, compiled at build time by
// postfx-shaderc (host-vertex / host-fragment: the effects' compiler path
// without the pass-interface checks) into SPIR-V that both scene renderers
// load unchanged (Vulkan directly, GL through GL_ARB_gl_spirv).
//
// Variants: the fragment stage is compiled once per set of scene buffers the
// renderer draws (colour always at SV_Target0, then depth, normals, velocity,
// masks in that order, each present only when defined):
//   PFX_DEPTH_SLOT, PFX_NORMALS_SLOT, PFX_VELOCITY_SLOT, PFX_MASKS_SLOT = N
// so a frame whose chain reads no velocity has no velocity attachment and
// computes none. Contents (docs/architecture.md, scene buffers):
//   colour   .rgb linear HDR radiance, .a glow mask = saturate(max(emissive))
//   depth    .r linear view depth d = -z_view > 0
//   normals  .xyz unit view-space normal turned toward the camera
//   velocity .xy screen motion previous -> this frame in pixels (x right,
//            y down), .z = 1 (drawn; the cleared 0 marks sky)
//   masks    .r heat, .g plasma glass, .b fire (the material's), .a 0
//
// Clip space is Vulkan's on both backends (NDC y = -1 is memory row 0, z in
// [0,1]); the renderers' matrices already follow it.
//
// Bindings (the postfx convention, set 0): b0 -> binding 0 (one cbuffer for
// both stages), t0..t2 -> bindings 1..3 (combined image samplers).

#define PFX_CAT_(a, b) a##b
#define PFX_CAT(a, b) PFX_CAT_(a, b)
#define PFX_TARGET(n) PFX_CAT(SV_Target, n)

cbuffer Draw : register(b0) {
  column_major float4x4 model;           // object -> world, this frame
  column_major float4x4 prev_model;      // object -> world, previous frame
  column_major float4x4 view;            // world -> view, this frame
  column_major float4x4 view_proj;       // world -> clip, this frame
  column_major float4x4 prev_view_proj;  // world -> clip, previous frame
  float4 base_color;       // material factor, linear
  float4 emissive;         // .rgb emissive radiance (strength applied), .a unused
  float4 masks;            // r heat, g glass, b fire, a 0
  float4 light_dir_view;   // .xyz unit vector toward the light (view space), .w ambient
  float4 light_color;      // .rgb, .a unused
  float4 shading;          // .x 0 lit / 1 cel, .y specular power, .z specular strength,
                           // .w cel specular threshold
  float4 shading2;         // .x cel silhouette threshold on N.V, .y cel lookup width (texels), .zw unused
  float4 texture_flags;    // .x base colour texture bound, .y emissive texture bound
  float2 target_size;      // pixels
};

Texture2D base_texture : register(t0);      // sRGB, decoded on read
SamplerState base_sampler : register(s0);
Texture2D emissive_texture : register(t1);  // sRGB, decoded on read
SamplerState emissive_sampler : register(s1);
Texture2D cel_lookup : register(t2);        // W x 1 diffuse steps (render/cel_lookup.hpp), nearest
SamplerState cel_sampler : register(s2);

struct VSIn {
  [[vk::location(0)]] float3 position : POSITION;
  [[vk::location(1)]] float3 prev_position : TEXCOORD1;
  [[vk::location(2)]] float3 normal : NORMAL;
  [[vk::location(3)]] float2 uv : TEXCOORD0;
};

struct VSOut {
  float4 position : SV_Position;
  [[vk::location(0)]] float3 view_pos : TEXCOORD0;
  [[vk::location(1)]] float3 view_normal : TEXCOORD1;
  [[vk::location(2)]] float2 uv : TEXCOORD2;
#ifdef PFX_VELOCITY_SLOT
  // Only where velocity is drawn: the vertex stage is compiled with and
  // without them, so no stage writes what the next does not read.
  [[vk::location(3)]] float4 clip_now : TEXCOORD3;
  [[vk::location(4)]] float4 clip_prev : TEXCOORD4;
#endif
};

VSOut VSMain(VSIn v) {
  VSOut o;
  // `precise` (no contraction into fused multiply-adds): this frame's and
  // the previous frame's clip positions are computed by the same operations
  // in the same order, so equal inputs give equal bits and a still scene
  // under a still camera has exactly zero velocity (llvmpipe otherwise fuses
  // one product and not the other: a 1-ulp, 2e-7 px, residue).
  precise const float4 world = mul(model, float4(v.position, 1.0));
  precise const float4 clip = mul(view_proj, world);
  o.position = clip;
#ifdef PFX_VELOCITY_SLOT
  precise const float4 prev_world = mul(prev_model, float4(v.prev_position, 1.0));
  precise const float4 prev_clip = mul(prev_view_proj, prev_world);
  o.clip_now = clip;
  o.clip_prev = prev_clip;
#endif
  o.view_pos = mul(view, world).xyz;
  // Normals: model's upper 3x3 (the renderers refuse nothing here; a
  // non-uniform scale tilts normals slightly, as in most engines' fast path).
  const float3 world_normal = mul((float3x3)model, v.normal);
  o.view_normal = mul((float3x3)view, world_normal);
  o.uv = v.uv;
  return o;
}

struct PSOut {
  float4 color : SV_Target0;
#ifdef PFX_DEPTH_SLOT
  float4 depth : PFX_TARGET(PFX_DEPTH_SLOT);
#endif
#ifdef PFX_NORMALS_SLOT
  float4 normals : PFX_TARGET(PFX_NORMALS_SLOT);
#endif
#ifdef PFX_VELOCITY_SLOT
  float4 velocity : PFX_TARGET(PFX_VELOCITY_SLOT);
#endif
#ifdef PFX_MASKS_SLOT
  float4 masks : PFX_TARGET(PFX_MASKS_SLOT);
#endif
};

float max3(float3 v) { return max(v.x, max(v.y, v.z)); }

PSOut PSMain(VSOut i, bool front : SV_IsFrontFace) {
  PSOut o;
  float3 n = normalize(i.view_normal);
  const float3 v = normalize(-i.view_pos);
  // Double-sided surfaces seen from behind, and interpolated normals that
  // lean away, are turned toward the camera.
  if (!front) n = -n;
  const float3 l = light_dir_view.xyz;
  const float3 h = normalize(l + v);  // the normalised half vector
  const float n_dot_l = saturate(dot(n, l));
  const float n_dot_h = saturate(dot(n, h));
  const float n_dot_v = dot(n, v);

  float4 albedo = base_color;
  if (texture_flags.x > 0.5) albedo *= base_texture.Sample(base_sampler, i.uv);
  float3 glow = emissive.rgb;
  if (texture_flags.y > 0.5) glow *= emissive_texture.Sample(emissive_sampler, i.uv).rgb;

  const float spec = pow(n_dot_h, shading.y);
  float3 radiance;
  if (shading.x < 0.5) {
    // Lit: Lambert + Blinn-Phong.
    radiance = albedo.rgb * (light_dir_view.w + n_dot_l * light_color.rgb) +
               shading.z * spec * light_color.rgb;
  } else {
    // Cel: the diffuse term through the step lookup (texel centres: N.L = 0
    // and 1 hit the end entries), specular on/off, black silhouette.
    const float width = shading2.y;
    const float u = (n_dot_l * (width - 1.0) + 0.5) / width;
    const float diffuse = cel_lookup.SampleLevel(cel_sampler, float2(u, 0.5), 0).r;
    const float spec_on = spec > shading.w ? 1.0 : 0.0;
    radiance = albedo.rgb * (light_dir_view.w + diffuse * light_color.rgb) +
               shading.z * spec_on * light_color.rgb;
    if (n_dot_v < shading2.x) radiance = float3(0.0, 0.0, 0.0);
  }
  radiance += glow;
  o.color = float4(radiance, saturate(max3(glow)));
#ifdef PFX_DEPTH_SLOT
  o.depth = float4(-i.view_pos.z, 0.0, 0.0, 1.0);
#endif
#ifdef PFX_NORMALS_SLOT
  o.normals = float4(n, 0.0);
#endif
#ifdef PFX_VELOCITY_SLOT
  const float2 ndc_now = i.clip_now.xy / i.clip_now.w;
  const float2 ndc_prev = i.clip_prev.xy / i.clip_prev.w;
  o.velocity = float4((ndc_now - ndc_prev) * 0.5 * target_size, 1.0, 0.0);
#endif
#ifdef PFX_MASKS_SLOT
  o.masks = masks;
#endif
  return o;
}
