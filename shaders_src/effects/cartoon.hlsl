// Cartoon / cel shading as a post-process (catalogue §7): no lighting data,
// so it quantises the image's luma and draws outlines.
// cel:   Y = Rec. 709 luminance (linear), Y' = its sRGB encoding (bands are
//        even to the eye), q = steps[min(floor(Y'·W), W − 1)] (the
//        "cel_steps" lookup, W = 256: the level's linear luminance), and
//        out.rgb = c.rgb · q / Y (hue and saturation kept), 0 where Y <= 0;
//        alpha kept.
// outline_sobel: line_color where |∇Y| of the INPUT (postfx/sobel.hlsli, L2)
//        exceeds edge_threshold, else the cel colour. Skipped unless
//        edges = sobel.
// outline_scene: line_color where postfx/scene_edges.hlsli finds a
//        silhouette or crease (as edges_depth_normal), else what it reads.
//        Skipped unless edges = depth_normal, so only then does the plan
//        ask the renderer for depth and normals.
#include "postfx/color.hlsli"
#include "postfx/scene_edges.hlsli"
#include "postfx/sobel.hlsli"

cbuffer Params : register(b0) {
  float edge_threshold;
  float depth_threshold;
  float normal_threshold;
  float3 line_color;
};

Texture2D source : register(t0);
Texture2D second : register(t1);
Texture2D third : register(t2);

float4 cel(float4 position : SV_Position) : SV_Target {
  const float4 c = source.Load(int3(int2(position.xy), 0));
  const float y = pfx_dot3(PFX_REC709, c.rgb);
  if (!(y > 0.0)) return float4(0.0, 0.0, 0.0, c.a);
  const float encoded = pfx_linear_to_srgb(float3(y, y, y)).x;
  const int index = clamp(int(encoded * 256.0), 0, 255);
  const float q = second.Load(int3(index, 0, 0)).r;
  precise float3 rgb = c.rgb * (q / y);
  return float4(rgb, c.a);
}

float4 outline_sobel(float4 position : SV_Position) : SV_Target {
  const int2 p = int2(position.xy);
  const float2 g = pfx_sobel(second, p);
  precise float m2 = g.x * g.x + g.y * g.y;
  const float4 c = source.Load(int3(p, 0));
  return sqrt(m2) > edge_threshold ? float4(line_color, c.a) : c;
}

float4 outline_scene(float4 position : SV_Position) : SV_Target {
  const int2 p = int2(position.xy);
  const float4 c = source.Load(int3(p, 0));
  return pfx_scene_edge(second, third, p, depth_threshold, normal_threshold) ? float4(line_color, c.a) : c;
}
