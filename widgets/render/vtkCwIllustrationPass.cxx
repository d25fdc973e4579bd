#include "vtkCwIllustrationPass.h"

#include <vtkCamera.h>
#include <vtkInformation.h>
#include <vtkInformationIntegerKey.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLError.h>
#include <vtkOpenGLFXAAFilter.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderUtilities.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLRenderer.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderState.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkSmartPointer.h>
#include <vtkTextureObject.h>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkCwIllustrationPass);
vtkInformationKeyMacro(vtkCwIllustrationPass, CUT_SURFACE, Integer);
vtkInformationKeyMacro(vtkCwIllustrationPass, TARGET, Integer);

namespace
{

enum QuadKind
{
  FeatureQuadKind = 0,
  RowQuadKind = 1,
  CompositeQuadKind = 2,
  TileQuadKind = 3,
  DilateQuadKind = 4,
  PackQuadKind = 5
};

// The tiles that the searches skip when empty: TileSize pixels square, dilated by TileDilation
// tiles, which must cover the largest search radius (16 pixels).
constexpr int TileSize = 8;
constexpr int TileDilation = 2;
static_assert(TileSize * TileDilation >= 16, "the dilated tiles must cover the search radius");

// The coarsest mipmap level of the normal buffer, whose blocks (2^level pixels) the feature
// pass compares for the bend of a surface (FeatureScaleStyle): 16 pixels.
constexpr int MaxScaleLevel = 4;

// Shared by the three full-screen passes: exact texel addressing and linear eye depth
// (distance along the view axis; 1e30 for the background).
const char* CommonDecl = R"GLSL(
uniform sampler2D cwDepth;
uniform float cwNear;
uniform float cwFar;
uniform int cwParallel;
uniform float cwEps;
ivec2 cwSize() { return textureSize(cwDepth, 0); }
// The normal buffer holds the view-space normal's x and y (z >= 0: the mappers light both
// sides, so visible normals face the viewer) and the cut-surface flag; its alpha the part tag
// (vtkCwIllustrationPass::PartTags; the buffer is written, never blended).
vec3 cwNormalOf(vec4 nf)
{
  vec2 xy = nf.xy * 2.0 - 1.0;
  return vec3(xy, sqrt(max(0.0, 1.0 - dot(xy, xy))));
}
bool cwInside(ivec2 q) { ivec2 s = cwSize(); return q.x >= 0 && q.y >= 0 && q.x < s.x && q.y < s.y; }
float cwLinearDepth(ivec2 q)
{
  // Clamped, not tested: the border pixels repeat (cheaper on llvmpipe than a branch).
  float d = texelFetch(cwDepth, clamp(q, ivec2(0), cwSize() - 1), 0).r;
  if (d >= 1.0) { return 1e30; }
  if (cwParallel == 1) { return cwNear + d * (cwFar - cwNear); }
  float zn = 2.0 * d - 1.0;
  return 2.0 * cwNear * cwFar / (cwFar + cwNear - zn * (cwFar - cwNear));
}
)GLSL";

// Pass 1. r: flags (1 near side of a depth discontinuity, 2 crease line, 4 crease of a cut
// surface, 8 cut surface), g: linear depth, b: local depth slope per pixel.
//
// Clean lines on scanned data (issue 18): within one part (the same tag in the normal buffer's
// alpha) a depth jump is a discontinuity only above cwScaleDepth, and a crease line also needs
// the surface to bend: the mean normals over blocks of about cwScaleWorld / 2 on either side
// (a level of the normal buffer's mipmaps, both blocks on this part alone) must differ by more
// than the scale angle. The stair steps average out in those means, where the normals of two
// neighbouring facets do not. Across a change of tag (a part boundary) and against the
// background the tests without scale hold.
const char* FeatureDecl = R"GLSL(
uniform sampler2D cwNormal;
uniform float cwCosCrease;
uniform float cwCosCutCrease;
uniform float cwScaleDepth;
uniform float cwScaleWorld;
uniform float cwScaleAngle;
uniform vec2 cwPixelWorld;
bool cwSamePart(vec4 a, vec4 b) { return abs(a.w - b.w) < 0.5 / 255.0; }
// The mean normal of a mipmap texel: its mean x and y, z from them.
vec3 cwMeanNormal(vec4 m)
{
  vec2 xy = m.xy * 2.0 - 1.0;
  return normalize(vec3(xy, sqrt(max(0.0, 1.0 - dot(xy, xy)))));
}
)GLSL";
const char* FeatureImpl = R"GLSL(
  ivec2 p = ivec2(texCoord * vec2(cwSize()));
  float z = cwLinearDepth(p);
  if (z > 1e29)
  {
    gl_FragData[0] = vec4(0.0, 1e30, 0.0, 0.0);
    return;
  }
  vec4 nf = texelFetch(cwNormal, p, 0);
  vec3 n = cwNormalOf(nf);
  bool cut = nf.z > 0.5;
  bool disc = false;
  bool crease = false;
  bool cutCrease = false;
  float slope = 0.0;
  ivec2 axes[2] = ivec2[2](ivec2(1, 0), ivec2(0, 1));
  ivec2 nbs[4] = ivec2[4](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
  // The neighbours' normal texels (+x, -x, +y, -y): their tags say which lie on this part.
  // Without a feature scale (CW_SCALE 0) and without cut surfaces in the scene (CW_CUTS 0)
  // only the crease lines need normals, of the +x and +y neighbours: two reads fewer.
  vec4 nq[4];
  for (int i = 0; i < 4; i += 2 - max(CW_CUTS, CW_SCALE))
  {
    nq[i] = texelFetch(cwNormal, clamp(p + nbs[i], ivec2(0), cwSize() - 1), 0);
  }
  bool bends[2] = bool[2](true, true);
#if CW_SCALE
  // The crease scale in pixels at this depth, as a mipmap level (blocks of 2^lod pixels);
  // below 2 pixels no bend test.
  float rs = cwScaleWorld / max(cwPixelWorld.x + cwPixelWorld.y * z, 1e-30);
  int lod = rs < 2.0 ? 0 : clamp(int(floor(log2(0.5 * rs) + 0.5)), 1, CW_MAX_LOD);
  float block = float(1 << lod);
  vec2 texel = 1.0 / vec2(cwSize());
#endif
  // The four neighbours' depths, read once (+x, -x, +y, -y) and reused by the crease test.
  float zn[4];
  for (int a = 0; a < 2; ++a)
  {
    float zp = cwLinearDepth(p + axes[a]);
    float zm = cwLinearDepth(p - axes[a]);
    zn[2 * a] = zp;
    zn[2 * a + 1] = zm;
    float zpp = cwLinearDepth(p + 2 * axes[a]);
    float zmm = cwLinearDepth(p - 2 * axes[a]);
    float dp = zp - z;
    float dm = zm - z;
#if CW_SCALE
    // Within this part, a jump below the feature scale is a stair step. Measured along the far
    // side's normal, not along the view ray: seen at a grazing angle a step of height h is a
    // depth jump of h / cos(angle) (at most 2 h here: angles past 60 degrees count as 60).
    float ep = zp < 1e29 && cwSamePart(nf, nq[2 * a])
      ? max(cwEps, cwScaleDepth / max(cwNormalOf(nq[2 * a]).z, 0.5)) : cwEps;
    float em = zm < 1e29 && cwSamePart(nf, nq[2 * a + 1])
      ? max(cwEps, cwScaleDepth / max(cwNormalOf(nq[2 * a + 1]).z, 0.5)) : cwEps;
#else
    float ep = cwEps;
    float em = cwEps;
#endif
    // The local slopes on this side (towards -e) and beyond the step (from +e to +2e); a
    // background pixel gives none. A step is a discontinuity when it is much larger than both:
    // creases and facets of a smooth surface change the slope, they do not jump.
    float sNear = zm > 1e29 ? 0.0 : abs(dm);
    float sFar = (zp > 1e29 || zpp > 1e29) ? 0.0 : abs(zpp - zp);
    if (dp > ep + 2.0 * max(sNear, sFar)) { disc = true; }
    sNear = zp > 1e29 ? 0.0 : abs(dp);
    sFar = (zm > 1e29 || zmm > 1e29) ? 0.0 : abs(zmm - zm);
    if (dm > em + 2.0 * max(sNear, sFar)) { disc = true; }
    float sp = zp > 1e29 ? 1e30 : abs(dp);
    float sm = zm > 1e29 ? 1e30 : abs(dm);
    float s = min(sp, sm);
    slope = max(slope, s > 1e29 ? 0.0 : s);
#if CW_SCALE
    // The surface's bend at the feature scale across this axis: the bend across this pixel
    // (between the blocks beside it) less the larger bend beside it (between those blocks and
    // the next ones out): a crease concentrates its bend, a curved surface spreads it, a stair
    // step's bend is small at the block scale. None where a block leaves this part (the
    // silhouette or the part boundary draws its own line there).
    if (lod > 0)
    {
      vec2 c = vec2(p) + 0.5;
      vec2 e = block * vec2(axes[a]);
      vec4 m0 = textureLod(cwNormal, (c - 3.0 * e) * texel, float(lod));
      vec4 m1 = textureLod(cwNormal, (c - e) * texel, float(lod));
      vec4 m2 = textureLod(cwNormal, (c + e) * texel, float(lod));
      vec4 m3 = textureLod(cwNormal, (c + 3.0 * e) * texel, float(lod));
      bool pure = cwSamePart(m0, nf) && cwSamePart(m1, nf) && cwSamePart(m2, nf) &&
        cwSamePart(m3, nf);
      vec3 n0 = cwMeanNormal(m0), n1 = cwMeanNormal(m1), n2 = cwMeanNormal(m2),
        n3 = cwMeanNormal(m3);
      float across = acos(clamp(dot(n1, n2), -1.0, 1.0));
      float beside = acos(clamp(min(dot(n0, n1), dot(n2, n3)), -1.0, 1.0));
      bends[a] = pure && across - beside > cwScaleAngle;
    }
#endif
  }
  for (int i = 0; i < 4; i += 2 - CW_CUTS)
  {
    float zq = zn[i];
    if (zq > 1e29)
    {
      cutCrease = cutCrease || cut;
      continue;
    }
    if (abs(zq - z) > cwEps + 2.0 * slope)
    {
      // Across a depth jump: a nearer occluder does not make a crease of this surface.
      if (zq > z) { cutCrease = cutCrease || cut; }
      continue;
    }
    vec4 qf = nq[i];
    vec3 qn = cwNormalOf(qf);
    float c = dot(n, qn);
    if (i == 0 || i == 2)
    {
      crease = crease || (c < cwCosCrease && (bends[i / 2] || !cwSamePart(nf, qf)));
    }
    if (cut && (qf.z < 0.5 || c < cwCosCutCrease)) { cutCrease = true; }
  }
  float flags = (disc ? 1.0 : 0.0) + (crease ? 2.0 : 0.0) + (cutCrease ? 4.0 : 0.0) +
    (cut ? 8.0 : 0.0);
  gl_FragData[0] = vec4(flags, z, slope, 0.0);
)GLSL";

// After 1: what the searches need of four pixels of a row in one texel (a quarter of the
// texture reads): per pixel, the linear depth of a discontinuity pixel, else 1e30; negated on a
// cut-surface crease; 1e30 past the image's right border. The image is (w + 3) / 4 wide.
const char* PackDecl = R"GLSL(
uniform sampler2D cwFeatures;
float cwSearchValue(ivec2 q, ivec2 s)
{
  vec4 f = texelFetch(cwFeatures, min(q, s - 1), 0);
  int flags = int(f.r + 0.5);
  float v = (flags & 1) != 0 ? f.g : 1e30;
  v = (flags & 4) != 0 ? -v : v;
  return q.x < s.x ? v : 1e30;
}
)GLSL";
const char* PackImpl = R"GLSL(
  // gl_FragCoord addresses the texel; texCoord is read only to keep its input alive.
  ivec2 t = ivec2(gl_FragCoord.xy) + ivec2(min(texCoord, vec2(0.0)));
  ivec2 s = textureSize(cwFeatures, 0);
  ivec2 q = ivec2(4 * t.x, t.y);
  gl_FragData[0] = vec4(cwSearchValue(q, s), cwSearchValue(q + ivec2(1, 0), s),
    cwSearchValue(q + ivec2(2, 0), s), cwSearchValue(q + ivec2(3, 0), s));
)GLSL";

// Then, per tile (TileSize square), r: the least depth of its discontinuity pixels (1e30 =
// none), g: 1 when it holds a cut-surface crease; then the same over TileDilation tiles around
// (min, max), which covers the search radius (<= 16): the searches skip the tiles without
// edges, and the shadow search the pixels that no discontinuity around can occlude (none is
// nearer the viewer by more than the threshold).
const char* TileDecl = R"GLSL(
uniform sampler2D cwPacked;
)GLSL";
const char* TileImpl = R"GLSL(
  ivec2 t = ivec2(gl_FragCoord.xy) + ivec2(min(texCoord, vec2(0.0)));
  ivec2 s = textureSize(cwPacked, 0);
  float zmin = 1e30;
  float crease = 0.0;
  for (int j = 0; j < CW_TILE; ++j)
  {
    for (int i = 0; i < CW_TILE / 4; ++i)
    {
      ivec2 q = ivec2(t.x * (CW_TILE / 4) + i, t.y * CW_TILE + j);
      if (q.x < s.x && q.y < s.y)
      {
        vec4 v = texelFetch(cwPacked, q, 0);
        vec4 a = abs(v);
        zmin = min(zmin, min(min(a.x, a.y), min(a.z, a.w)));
        if (min(min(v.x, v.y), min(v.z, v.w)) < 0.0) { crease = 1.0; }
      }
    }
  }
  gl_FragData[0] = vec4(zmin, crease, 0.0, 0.0);
)GLSL";
const char* DilateDecl = R"GLSL(
uniform sampler2D cwTiles;
)GLSL";
const char* DilateImpl = R"GLSL(
  ivec2 t = ivec2(gl_FragCoord.xy) + ivec2(min(texCoord, vec2(0.0)));
  ivec2 s = textureSize(cwTiles, 0);
  vec2 found = vec2(1e30, 0.0);
  for (int j = -CW_TILE_DILATION; j <= CW_TILE_DILATION; ++j)
  {
    for (int i = -CW_TILE_DILATION; i <= CW_TILE_DILATION; ++i)
    {
      ivec2 q = t + ivec2(i, j);
      if (q.x >= 0 && q.y >= 0 && q.x < s.x && q.y < s.y)
      {
        vec2 f = texelFetch(cwTiles, q, 0).rg;
        found = vec2(min(found.x, f.x), max(found.y, f.y));
      }
    }
  }
  gl_FragData[0] = vec4(found, 0.0, 0.0);
)GLSL";

// Pass 2. Per pixel, along its row within cwRadius, two candidates for the column search: r:
// |dx| of the nearest discontinuity pixel (63 = none) + 64 |dx| of the nearest cut-surface
// crease (63 = none), g: the former's depth; b, a: |dx| (1e4 = none) and depth of the
// discontinuity pixel nearest the viewer (the likeliest occluder of the pixels around, when the
// nearest is the far surface's own edge). One target, so the column search reads one texel a
// row. cwRadius <= 16 keeps the packed distances exact.
const char* RowDecl = R"GLSL(
uniform sampler2D cwPacked;
uniform sampler2D cwTiles;
uniform int cwRadius;
void cwTake(float v, int dx, inout vec4 best, inout float crease)
{
  if (abs(dx) > cwRadius) { return; }
  float zd = abs(v);
  float ad = abs(float(dx));
  if (zd < 1e29)
  {
    if (ad < best.x) { best.xy = vec2(ad, zd); }
    if (zd < best.w || (zd == best.w && ad < best.z)) { best.zw = vec2(ad, zd); }
  }
  if (v < 0.0 && ad < crease) { crease = ad; }
}
)GLSL";
const char* RowImpl = R"GLSL(
  ivec2 p = ivec2(texCoord * vec2(cwSize()));
  vec4 best = vec4(63.0, 0.0, 1e4, 1e30);
  float crease = 63.0;
  vec2 tile = texelFetch(cwTiles, p / CW_TILE, 0).rg;
  if (tile.x > 1e29 && tile.y < 0.5)
  {
    gl_FragData[0] = vec4(63.0 + 64.0 * 63.0, 0.0, 1e4, 1e30);
    return;
  }
  // Left to right, as a scan of dx = -R..R would go (the same ties).
  int j0 = max(p.x - cwRadius, 0) / 4;
  int j1 = min(p.x + cwRadius, cwSize().x - 1) / 4;
  for (int j = j0; j <= j1; ++j)
  {
    vec4 t = texelFetch(cwPacked, ivec2(j, p.y), 0);
    int dx = 4 * j - p.x;
    cwTake(t.x, dx, best, crease);
    cwTake(t.y, dx + 1, best, crease);
    cwTake(t.z, dx + 2, best, crease);
    cwTake(t.w, dx + 3, best, crease);
  }
  gl_FragData[0] = vec4(best.x + 64.0 * crease, best.yzw);
)GLSL";

// Pass 3: the column search, then the effects.
const char* CompositeDecl = R"GLSL(
uniform sampler2D cwColor;
uniform sampler2D cwNormal;
uniform sampler2D cwFeatures;
uniform sampler2D cwRows;
uniform sampler2D cwTiles;
uniform int cwRadius;
uniform int cwShadows;
uniform float cwShadowRadius;
uniform float cwShadowDepth;
uniform float cwSMin;
uniform float cwSMax;
uniform float cwTMin;
uniform float cwTMax;
uniform int cwShading;
uniform float cwShadingRadius;
uniform float cwShadingStrength;
uniform float cwShadingAmbient;
uniform vec3 cwLight;
uniform int cwLines;
uniform float cwLineDarkness;
uniform int cwFade;
uniform int cwFadeTargets;
uniform float cwDimming;
uniform float cwDesaturation;
uniform float cwDepthMin;
uniform float cwDepthMax;
uniform vec3 cwBackground;
uniform int cwCopyBackground;
// cw::EdgeShadowGamma, section 5.4.
float cwGamma(float dImg, float dDepth)
{
  if (dImg >= cwShadowRadius) { return 0.0; }
  float alpha = clamp(dDepth / cwShadowDepth, 0.0, 1.0);
  float s = (1.0 - alpha) * cwSMax + alpha * cwSMin;
  float t = (1.0 - alpha) * cwTMax + alpha * cwTMin;
  return s * pow(abs(cwShadowRadius - max(dImg, 0.0)) / cwShadowRadius, t);
}
)GLSL";
const char* CompositeImpl = R"GLSL(
  ivec2 p = ivec2(texCoord * vec2(cwSize()));
  vec4 f = texelFetch(cwFeatures, p, 0);
  float z = f.g;
  if (z > 1e29)
  {
    // Background: already cleared to the renderer's background, unless that is a gradient or
    // an image, which the scene pass drew.
    if (cwCopyBackground == 0) { discard; }
    gl_FragData[0] = texelFetch(cwColor, p, 0);
    gl_FragDepth = 1.0;
    return;
  }
  vec4 color = texelFetch(cwColor, p, 0);
  // The scene's depth, from the linear depth (one texture read less).
  gl_FragDepth = cwParallel == 1 ? (z - cwNear) / (cwFar - cwNear)
    : 0.5 * ((cwFar + cwNear) / (cwFar - cwNear) - 2.0 * cwFar * cwNear / ((cwFar - cwNear) * z)) + 0.5;
  vec3 rgb = color.rgb;
  int flags = int(f.r + 0.5);
  bool cut = (flags & 8) != 0;
  float gamma = 0.0;
  float creaseDist = 1e4;
  // A far-side pixel on the near surface itself (a slanted one) is no shadow: its depth grows
  // with the distance by its own slope.
  float slope = f.b;
  vec2 tile = texelFetch(cwTiles, p / CW_TILE, 0).rg;
  // Exact skips: a shadow needs a discontinuity pixel nearer the viewer by more than cwEps,
  // edge shading a crease, within the radius, hence within the dilated tile.
  bool doShadow = cwShadows == 1 && tile.x < z - cwEps;
  bool shade = cwShading == 1 && cut && tile.y > 0.5;
  if (doShadow || shade)
  {
    // The nearest occluding discontinuity pixel decides (squared distances; one pow a pixel).
    float bestD2 = 1e8;
    float bestDepth = 0.0;
    float creaseD2 = 1e8;
    // Rows outwards from this one (0, -1, +1, -2, +2, ...): once k^2 exceeds the best squared
    // distance found, no farther row can hold a nearer candidate, so the search stops early
    // near edges. Ties go to the smaller dy, the candidate the -R..R scan would have kept: the
    // result is that scan's, exactly.
    int bestDy = 1000;
    for (int k = 0; k <= cwRadius; ++k)
    {
      float k2 = float(k * k);
      if ((!doShadow || k2 > bestD2) && (!shade || k2 > creaseD2)) { break; }
      for (int side = 0; side < 2; ++side)
      {
        if (k == 0 && side == 1) { break; }
        int dy = side == 0 ? -k : k;
        ivec2 q = p + ivec2(0, dy);
        if (!cwInside(q)) { continue; }
        vec4 r = texelFetch(cwRows, q, 0);
        float c = floor(r.x / 64.0);
        float n = r.x - 64.0 * c;
        if (doShadow)
        {
          if (n < 63.0)
          {
            float d2 = n * n + k2;
            float dDepth = z - r.y;
            if ((d2 < bestD2 || (d2 == bestD2 && dy < bestDy)) &&
              dDepth > cwEps + 1.5 * slope * sqrt(d2))
            {
              bestD2 = d2; bestDepth = dDepth; bestDy = dy;
            }
            d2 = r.z * r.z + k2;
            dDepth = z - r.w;
            if ((d2 < bestD2 || (d2 == bestD2 && dy < bestDy)) &&
              dDepth > cwEps + 1.5 * slope * sqrt(d2))
            {
              bestD2 = d2; bestDepth = dDepth; bestDy = dy;
            }
          }
        }
#if CW_CUTS
        if (shade)
        {
          if (c < 63.0) { creaseD2 = min(creaseD2, c * c + k2); }
        }
#endif
      }
    }
    if (bestD2 < 1e7) { gamma = cwGamma(sqrt(bestD2), bestDepth); }
    if (creaseD2 < 1e7) { creaseDist = sqrt(creaseD2); }
  }
  rgb *= 1.0 - gamma;
#if CW_CUTS
  if (cwShading == 1 && cut && creaseDist < cwShadingRadius)
  {
    vec3 n = cwNormalOf(texelFetch(cwNormal, p, 0));
    float diffuse = cwShadingAmbient + (1.0 - cwShadingAmbient) * max(dot(n, cwLight), 0.0);
    float w = cwShadingStrength * (1.0 - creaseDist / cwShadingRadius);
    rgb = mix(rgb, rgb * diffuse, w);
  }
#endif
  if (cwLines == 1 && (flags & 3) != 0) { rgb *= 1.0 - cwLineDarkness; }
  // A target (0.25 or 1 in the normal buffer's third channel) keeps its colour.
  float tz = cwFade == 1 && cwFadeTargets == 0 ? texelFetch(cwNormal, p, 0).z : 0.0;
  bool target = (tz > 0.125 && tz < 0.5) || tz > 0.875;
  if (cwFade == 1 && !target)
  {
    float t = clamp((z - cwDepthMin) / max(cwDepthMax - cwDepthMin, 1e-12), 0.0, 1.0);
    float grey = dot(rgb, vec3(0.299, 0.587, 0.114));
    rgb = mix(rgb, vec3(grey), cwDesaturation * t);
    rgb = mix(rgb, cwBackground, cwDimming * t);
  }
  gl_FragData[0] = vec4(rgb, color.a);
)GLSL";

vtkTextureObject* NewTexture(vtkOpenGLRenderWindow* renWin, int internalFormat, int format,
  int dataType, int components, int vtkType, int w, int h)
{
  vtkTextureObject* t = vtkTextureObject::New();
  t->SetContext(renWin);
  t->SetInternalFormat(internalFormat);
  t->SetFormat(format);
  t->SetDataType(dataType);
  t->SetMinificationFilter(vtkTextureObject::Nearest);
  t->SetMagnificationFilter(vtkTextureObject::Nearest);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->Allocate2D(w, h, components, vtkType);
  return t;
}

// Uniforms a program's compiler dropped (unused in that stage) are skipped, not errors.
void SetI(vtkShaderProgram* prog, const char* name, int value)
{
  if (prog->IsUniformUsed(name))
  {
    prog->SetUniformi(name, value);
  }
}

void SetF(vtkShaderProgram* prog, const char* name, float value)
{
  if (prog->IsUniformUsed(name))
  {
    prog->SetUniformf(name, value);
  }
}

void Set3F(vtkShaderProgram* prog, const char* name, const float value[3])
{
  if (prog->IsUniformUsed(name))
  {
    prog->SetUniform3f(name, value);
  }
}

template <class T>
void Release(T*& object)
{
  if (object)
  {
    object->Delete();
    object = nullptr;
  }
}

} // namespace

vtkCwIllustrationPass::vtkCwIllustrationPass() = default;

vtkCwIllustrationPass::~vtkCwIllustrationPass()
{
  if (this->GBuffer || this->CompositeQuad)
  {
    vtkErrorMacro(<< "ReleaseGraphicsResources() was not called before destruction; "
                  << "the render window must release its passes first");
  }
  if (this->FXAA)
  {
    this->FXAA->Delete();
  }
}

void vtkCwIllustrationPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const cw::IllustrationStyle& s = this->Style;
  os << indent << "ModelSize: " << this->ModelSize << "\n";
  os << indent << "EdgeShadows: " << (s.EdgeShadows.Enabled ? "on" : "off")
     << " ImageRadius=" << s.EdgeShadows.ImageRadius
     << " DepthFraction=" << s.EdgeShadows.DepthFraction << " S=[" << s.EdgeShadows.SMin << ", "
     << s.EdgeShadows.SMax << "] T=[" << s.EdgeShadows.TMin << ", " << s.EdgeShadows.TMax
     << "] Threshold=" << s.EdgeShadows.Threshold << "\n";
  os << indent << "EdgeShading: " << (s.EdgeShading.Enabled ? "on" : "off")
     << " ImageRadius=" << s.EdgeShading.ImageRadius << " Strength=" << s.EdgeShading.Strength
     << " Ambient=" << s.EdgeShading.Ambient << " CreaseAngle=" << s.EdgeShading.CreaseAngle
     << " Light=(" << s.EdgeShading.LightDirection[0] << ", " << s.EdgeShading.LightDirection[1]
     << ", " << s.EdgeShading.LightDirection[2] << ")\n";
  os << indent << "DepthCue: lines " << (s.DepthCue.Lines ? "on" : "off")
     << " LineDarkness=" << s.DepthCue.LineDarkness << " CreaseAngle=" << s.DepthCue.CreaseAngle
     << "; fade " << (s.DepthCue.Fade ? "on" : "off") << " Dimming=" << s.DepthCue.Dimming
     << " Desaturation=" << s.DepthCue.Desaturation << "\n";
  os << indent << "FeatureScale: " << this->FeatureScale << " ("
     << (s.FeatureScale.Enabled ? "on" : "off") << " DepthFactor=" << s.FeatureScale.DepthFactor
     << " CreaseFactor=" << s.FeatureScale.CreaseFactor
     << " CreaseAngleFraction=" << s.FeatureScale.CreaseAngleFraction << ")\n";
  os << indent << "Antialias: " << (s.Antialias ? "on (FXAA)" : "off") << "\n";
}

void vtkCwIllustrationPass::SetStyle(const cw::IllustrationStyle& style)
{
  auto clamp = [](double v, double lo, double hi) { return std::min(std::max(v, lo), hi); };
  cw::IllustrationStyle s = style;
  s.EdgeShadows.ImageRadius = clamp(s.EdgeShadows.ImageRadius, 0.5, 16.0);
  s.EdgeShadows.DepthFraction = clamp(s.EdgeShadows.DepthFraction, 1e-6, 1.0);
  s.EdgeShadows.SMin = clamp(s.EdgeShadows.SMin, 0.0, 1.0);
  s.EdgeShadows.SMax = clamp(s.EdgeShadows.SMax, s.EdgeShadows.SMin, 1.0);
  s.EdgeShadows.TMin = clamp(s.EdgeShadows.TMin, 1e-3, 100.0);
  s.EdgeShadows.TMax = clamp(s.EdgeShadows.TMax, s.EdgeShadows.TMin, 100.0);
  s.EdgeShadows.Threshold = clamp(s.EdgeShadows.Threshold, 0.0, 1.0);
  s.EdgeShading.ImageRadius = clamp(s.EdgeShading.ImageRadius, 0.5, 16.0);
  s.EdgeShading.Strength = clamp(s.EdgeShading.Strength, 0.0, 1.0);
  s.EdgeShading.Ambient = clamp(s.EdgeShading.Ambient, 0.0, 1.0);
  s.EdgeShading.CreaseAngle = clamp(s.EdgeShading.CreaseAngle, 0.1, 179.9);
  s.DepthCue.LineDarkness = clamp(s.DepthCue.LineDarkness, 0.0, 1.0);
  s.DepthCue.CreaseAngle = clamp(s.DepthCue.CreaseAngle, 0.1, 179.9);
  s.DepthCue.Dimming = clamp(s.DepthCue.Dimming, 0.0, 1.0);
  s.DepthCue.Desaturation = clamp(s.DepthCue.Desaturation, 0.0, 1.0);
  s.FeatureScale.DepthFactor = clamp(s.FeatureScale.DepthFactor, 0.0, 100.0);
  s.FeatureScale.CreaseFactor = clamp(s.FeatureScale.CreaseFactor, 0.0, 100.0);
  s.FeatureScale.CreaseAngleFraction = clamp(s.FeatureScale.CreaseAngleFraction, 0.0, 1.0);
  this->Style = s;
  this->Modified();
}

void vtkCwIllustrationPass::InitializeGraphicsResources(vtkOpenGLRenderWindow* renWin, int w, int h)
{
  if (!this->ColorTexture)
  {
    this->ColorTexture =
      NewTexture(renWin, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 4, VTK_UNSIGNED_CHAR, w, h);
    this->NormalTexture =
      NewTexture(renWin, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 4, VTK_UNSIGNED_CHAR, w, h);
    // Mipmaps (made after each G-buffer when there is a feature scale, the minification filter
    // set in Render) for the feature scale's block means; texelFetch reads level 0.
    this->NormalTexture->SetMaxLevel(MaxScaleLevel);
    // Linear depth must keep well below D_depth (0.5 % of the model): 32-bit floats.
    this->FeatureTexture = NewTexture(renWin, GL_RGBA32F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT, w, h);
    this->RowTexture = NewTexture(renWin, GL_RGBA32F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT, w, h);
    this->PackedTexture =
      NewTexture(renWin, GL_RGBA32F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT, (w + 3) / 4, h);
    this->TileTexture = NewTexture(renWin, GL_RG32F, GL_RG, GL_FLOAT, 2, VTK_FLOAT,
      (w + TileSize - 1) / TileSize, (h + TileSize - 1) / TileSize);
    this->DilatedTileTexture = NewTexture(renWin, GL_RG32F, GL_RG, GL_FLOAT, 2, VTK_FLOAT,
      (w + TileSize - 1) / TileSize, (h + TileSize - 1) / TileSize);
    this->DepthTexture = vtkTextureObject::New();
    this->DepthTexture->SetContext(renWin);
    this->DepthTexture->SetMinificationFilter(vtkTextureObject::Nearest);
    this->DepthTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->DepthTexture->AllocateDepth(w, h, vtkTextureObject::Float32);
    this->DepthCopy = vtkTextureObject::New();
    this->DepthCopy->SetContext(renWin);
    this->DepthCopy->AllocateDepth(w, h, vtkTextureObject::Float32);
  }
  if (!this->GBuffer)
  {
    this->GBuffer = vtkOpenGLFramebufferObject::New();
    this->GBuffer->SetContext(renWin);
    this->PostBuffer = vtkOpenGLFramebufferObject::New();
    this->PostBuffer->SetContext(renWin);
    this->TileBuffer = vtkOpenGLFramebufferObject::New();
    this->TileBuffer->SetContext(renWin);
  }
  this->ColorTexture->Resize(w, h);
  this->NormalTexture->Resize(w, h);
  this->FeatureTexture->Resize(w, h);
  this->RowTexture->Resize(w, h);
  this->PackedTexture->Resize((w + 3) / 4, h);
  this->TileTexture->Resize((w + TileSize - 1) / TileSize, (h + TileSize - 1) / TileSize);
  this->DilatedTileTexture->Resize((w + TileSize - 1) / TileSize, (h + TileSize - 1) / TileSize);
  this->DepthTexture->Resize(w, h);
  this->DepthCopy->Resize(w, h);
}

void vtkCwIllustrationPass::ComputeScreenRect(vtkRenderer* r, int w, int h)
{
  // The union of the visible props' screen rectangles (each its bounding box's projection:
  // much tighter than the whole scene's box seen obliquely); the whole image when a corner
  // lies behind the camera.
  this->Rect[0] = this->Rect[1] = 0;
  this->Rect[2] = w;
  this->Rect[3] = h;
  vtkMatrix4x4* m =
    r->GetActiveCamera()->GetCompositeProjectionTransformMatrix(r->GetTiledAspectRatio(), -1, 1);
  double x0 = VTK_DOUBLE_MAX, y0 = VTK_DOUBLE_MAX, x1 = -VTK_DOUBLE_MAX, y1 = -VTK_DOUBLE_MAX;
  vtkPropCollection* props = r->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    const double* b = prop->GetVisibility() ? prop->GetBounds() : nullptr;
    if (!b || !(b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5]))
    {
      continue; // hidden, empty or 2D (drawn over the effects)
    }
    for (int i = 0; i < 8; ++i)
    {
      const double c[4] = { b[i & 1], b[2 + ((i >> 1) & 1)], b[4 + ((i >> 2) & 1)], 1.0 };
      double q[4];
      m->MultiplyPoint(c, q);
      if (!(q[3] > 1e-12))
      {
        return;
      }
      const double px = 0.5 * (q[0] / q[3] + 1.0) * w, py = 0.5 * (q[1] / q[3] + 1.0) * h;
      x0 = std::min(x0, px);
      x1 = std::max(x1, px);
      y0 = std::min(y0, py);
      y1 = std::max(y1, py);
    }
  }
  if (x0 > x1)
  {
    this->Rect[0] = this->Rect[1] = this->Rect[2] = this->Rect[3] = 0;
    return;
  }
  // Widened by the largest search radius (16: the row search reads that far beside the
  // geometry) and a few pixels for rounding.
  const double margin = 20.0;
  auto clampTo = [](double v, int hi)
  { return static_cast<int>(std::min(std::max(v, 0.0), double(hi))); };
  this->Rect[0] = clampTo(std::floor(x0 - margin), w);
  this->Rect[1] = clampTo(std::floor(y0 - margin), h);
  this->Rect[2] = clampTo(std::ceil(x1 + margin), w);
  this->Rect[3] = clampTo(std::ceil(y1 + margin), h);
  if (this->Rect[2] <= this->Rect[0] || this->Rect[3] <= this->Rect[1])
  {
    this->Rect[0] = this->Rect[1] = this->Rect[2] = this->Rect[3] = 0;
  }
}

void vtkCwIllustrationPass::RenderGBuffer(const vtkRenderState* s, int w, int h)
{
  // The overlay (labels) must not go through the effects: hold it back from the delegate and
  // draw it after the composite.
  vtkRenderStepsPass* steps = vtkRenderStepsPass::SafeDownCast(this->DelegatePass);
  vtkSmartPointer<vtkRenderPass> overlay = steps ? steps->GetOverlayPass() : nullptr;
  if (overlay)
  {
    steps->SetOverlayPass(nullptr);
  }

  this->PreRender(s);
  this->GBuffer->SaveCurrentBindingsAndBuffers();
  this->GBuffer->Bind();
  this->GBuffer->AddColorAttachment(0, this->ColorTexture);
  this->GBuffer->AddColorAttachment(1, this->NormalTexture);
  this->GBuffer->ActivateDrawBuffers(2);
  this->GBuffer->AddDepthAttachment(this->DepthTexture);
  this->GBuffer->StartNonOrtho(w, h);

  // The normal buffer is written, never blended (its alpha is 1 anyway): one blend less per
  // fragment.
  glDisablei(GL_BLEND, 1);
  // The G-buffer starts at (0, 0): a render state that names it makes the camera pass set
  // its viewport there, whatever this renderer's origin in the window.
  vtkRenderState gs(s->GetRenderer());
  gs.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
  gs.SetFrameBuffer(this->GBuffer);
  this->DelegatePass->Render(&gs);
  if (glIsEnabledi(GL_BLEND, 0))
  {
    glEnablei(GL_BLEND, 1); // as the state cache believes it is
  }
  this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();

  this->GBuffer->UnBind();
  this->GBuffer->RestorePreviousBindingsAndBuffers();
  this->PostRender(s);
  if (this->QuadScaled == 1)
  {
    // The normal buffer's block means for the feature scale (and a complete texture: its
    // minification filter then reads mipmaps).
    this->NormalTexture->Activate();
    glGenerateMipmap(GL_TEXTURE_2D);
    this->NormalTexture->Deactivate();
  }

  if (overlay)
  {
    steps->SetOverlayPass(overlay);
  }
}

bool vtkCwIllustrationPass::RenderQuad(
  vtkOpenGLRenderWindow* renWin, vtkOpenGLQuadHelper*& helper, int kind)
{
  if (!helper)
  {
    std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    std::string decl = "#define CW_MAX_LOD " + std::to_string(MaxScaleLevel) +
      "\n#define CW_TILE " + std::to_string(TileSize) + "\n#define CW_TILE_DILATION " +
      std::to_string(TileDilation) + "\n#define CW_CUTS " + std::to_string(this->QuadCuts) +
      "\n#define CW_SCALE " + std::to_string(this->QuadScaled) + "\n" + CommonDecl;
    std::string impl;
    switch (kind)
    {
      case FeatureQuadKind:
        decl += FeatureDecl;
        impl = FeatureImpl;
        break;
      case RowQuadKind:
        decl += RowDecl;
        impl = RowImpl;
        break;
      case TileQuadKind:
        decl += TileDecl;
        impl = TileImpl;
        break;
      case DilateQuadKind:
        decl += DilateDecl;
        impl = DilateImpl;
        break;
      case PackQuadKind:
        decl += PackDecl;
        impl = PackImpl;
        break;
      default:
        decl += CompositeDecl;
        impl = CompositeImpl;
        break;
    }
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Decl", decl);
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl", impl);
    helper = new vtkOpenGLQuadHelper(
      renWin, vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), "");
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(helper->Program);
  }
  if (!helper->Program || !helper->Program->GetCompiled())
  {
    vtkErrorMacro(<< "could not build the illustration shader " << kind
                  << "; the OpenGL driver needs GLSL 1.50 (OpenGL 3.2)");
    return false;
  }
  vtkShaderProgram* prog = helper->Program;
  const cw::IllustrationStyle& st = this->Style;
  const double depthRange = st.EdgeShadows.DepthFraction * this->FrameModelSize;
  int radius = 0;
  if (st.EdgeShadows.Enabled)
  {
    radius = std::max(radius, static_cast<int>(std::ceil(st.EdgeShadows.ImageRadius)));
  }
  if (st.EdgeShading.Enabled)
  {
    radius = std::max(radius, static_cast<int>(std::ceil(st.EdgeShading.ImageRadius)));
  }

  this->DepthTexture->Activate();
  SetI(prog, "cwDepth", this->DepthTexture->GetTextureUnit());
  SetF(prog, "cwNear", static_cast<float>(this->Near));
  SetF(prog, "cwFar", static_cast<float>(this->Far));
  SetI(prog, "cwParallel", this->Parallel);
  SetF(prog, "cwEps", static_cast<float>(st.EdgeShadows.Threshold * depthRange));
  if (kind == FeatureQuadKind)
  {
    this->NormalTexture->Activate();
    SetI(prog, "cwNormal", this->NormalTexture->GetTextureUnit());
    SetF(prog, "cwCosCrease",
      static_cast<float>(std::cos(vtkMath::RadiansFromDegrees(st.DepthCue.CreaseAngle))));
    SetF(prog, "cwCosCutCrease",
      static_cast<float>(std::cos(vtkMath::RadiansFromDegrees(st.EdgeShading.CreaseAngle))));
    const bool scaled = st.FeatureScale.Enabled && this->FeatureScale > 0;
    SetF(prog, "cwScaleDepth",
      scaled ? static_cast<float>(st.FeatureScale.DepthFactor * this->FeatureScale) : 0.0f);
    SetF(prog, "cwScaleWorld",
      scaled ? static_cast<float>(st.FeatureScale.CreaseFactor * this->FeatureScale) : 0.0f);
    SetF(prog, "cwScaleAngle",
      static_cast<float>(st.FeatureScale.CreaseAngleFraction *
        vtkMath::RadiansFromDegrees(st.DepthCue.CreaseAngle)));
    const float pw[2] = { static_cast<float>(this->PixelWorld[0]),
      static_cast<float>(this->PixelWorld[1]) };
    if (prog->IsUniformUsed("cwPixelWorld"))
    {
      prog->SetUniform2f("cwPixelWorld", pw);
    }
  }
  else if (kind == RowQuadKind)
  {
    this->PackedTexture->Activate();
    this->DilatedTileTexture->Activate();
    SetI(prog, "cwPacked", this->PackedTexture->GetTextureUnit());
    SetI(prog, "cwTiles", this->DilatedTileTexture->GetTextureUnit());
    SetI(prog, "cwRadius", radius);
  }
  else if (kind == TileQuadKind)
  {
    this->PackedTexture->Activate();
    SetI(prog, "cwPacked", this->PackedTexture->GetTextureUnit());
  }
  else if (kind == PackQuadKind)
  {
    this->FeatureTexture->Activate();
    SetI(prog, "cwFeatures", this->FeatureTexture->GetTextureUnit());
  }
  else if (kind == DilateQuadKind)
  {
    this->TileTexture->Activate();
    SetI(prog, "cwTiles", this->TileTexture->GetTextureUnit());
  }
  else
  {
    this->ColorTexture->Activate();
    this->NormalTexture->Activate();
    this->FeatureTexture->Activate();
    this->RowTexture->Activate();
    SetI(prog, "cwColor", this->ColorTexture->GetTextureUnit());
    SetI(prog, "cwNormal", this->NormalTexture->GetTextureUnit());
    SetI(prog, "cwFeatures", this->FeatureTexture->GetTextureUnit());
    SetI(prog, "cwRows", this->RowTexture->GetTextureUnit());
    this->DilatedTileTexture->Activate();
    SetI(prog, "cwTiles", this->DilatedTileTexture->GetTextureUnit());
    SetI(prog, "cwRadius", radius);
    SetI(prog, "cwShadows", st.EdgeShadows.Enabled ? 1 : 0);
    SetF(prog, "cwShadowRadius", static_cast<float>(st.EdgeShadows.ImageRadius));
    SetF(prog, "cwShadowDepth", static_cast<float>(std::max(depthRange, 1e-30)));
    SetF(prog, "cwSMin", static_cast<float>(st.EdgeShadows.SMin));
    SetF(prog, "cwSMax", static_cast<float>(st.EdgeShadows.SMax));
    SetF(prog, "cwTMin", static_cast<float>(st.EdgeShadows.TMin));
    SetF(prog, "cwTMax", static_cast<float>(st.EdgeShadows.TMax));
    SetI(prog, "cwShading", st.EdgeShading.Enabled ? 1 : 0);
    SetF(prog, "cwShadingRadius", static_cast<float>(st.EdgeShading.ImageRadius));
    SetF(prog, "cwShadingStrength", static_cast<float>(st.EdgeShading.Strength));
    SetF(prog, "cwShadingAmbient", static_cast<float>(st.EdgeShading.Ambient));
    double l[3] = { st.EdgeShading.LightDirection[0], st.EdgeShading.LightDirection[1],
      st.EdgeShading.LightDirection[2] };
    if (vtkMath::Normalize(l) == 0.0)
    {
      l[2] = 1.0;
    }
    float lf[3] = { static_cast<float>(l[0]), static_cast<float>(l[1]), static_cast<float>(l[2]) };
    Set3F(prog, "cwLight", lf);
    SetI(prog, "cwLines", st.DepthCue.Lines ? 1 : 0);
    SetF(prog, "cwLineDarkness", static_cast<float>(st.DepthCue.LineDarkness));
    SetI(prog, "cwFade", st.DepthCue.Fade ? 1 : 0);
    SetI(prog, "cwFadeTargets", st.Emphasis.TargetsFade || !st.Emphasis.Enabled ? 1 : 0);
    SetF(prog, "cwDimming", static_cast<float>(st.DepthCue.Dimming));
    SetF(prog, "cwDesaturation", static_cast<float>(st.DepthCue.Desaturation));
    SetF(prog, "cwDepthMin", static_cast<float>(this->DepthMin));
    SetF(prog, "cwDepthMax", static_cast<float>(this->DepthMax));
    float bg[3] = { static_cast<float>(this->Background[0]),
      static_cast<float>(this->Background[1]), static_cast<float>(this->Background[2]) };
    Set3F(prog, "cwBackground", bg);
    SetI(prog, "cwCopyBackground", this->CopyBackground);
  }
  helper->Render();
  this->DepthTexture->Deactivate();
  this->NormalTexture->Deactivate();
  this->FeatureTexture->Deactivate();
  this->ColorTexture->Deactivate();
  this->RowTexture->Deactivate();
  this->PackedTexture->Deactivate();
  this->TileTexture->Deactivate();
  this->DilatedTileTexture->Deactivate();
  return true;
}

void vtkCwIllustrationPass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  vtkRenderer* r = s->GetRenderer();
  vtkOpenGLRenderWindow* renWin = static_cast<vtkOpenGLRenderWindow*>(r->GetRenderWindow());
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLState::ScopedglEnableDisable bsaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable dsaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglDepthFunc dfsaver(ostate);
  if (!this->DelegatePass)
  {
    vtkWarningMacro(<< "no delegate: set a vtkRenderStepsPass as the delegate");
    return;
  }

  int x, y, w, h;
  r->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  this->InitializeGraphicsResources(renWin, w, h);

  // Per-frame measures: clipping range, model size, depth range of the visible props.
  vtkCamera* cam = r->GetActiveCamera();
  cam->GetClippingRange(this->Near, this->Far);
  this->Parallel = cam->GetParallelProjection() ? 1 : 0;
  r->GetBackground(this->Background);
  double b[6];
  r->ComputeVisiblePropBounds(b);
  if (b[0] <= b[1])
  {
    this->FrameModelSize = ((b[1] - b[0]) + (b[3] - b[2]) + (b[5] - b[4])) / 3.0;
    double pos[3], dop[3];
    cam->GetPosition(pos);
    cam->GetDirectionOfProjection(dop);
    this->DepthMin = VTK_DOUBLE_MAX;
    this->DepthMax = -VTK_DOUBLE_MAX;
    for (int i = 0; i < 8; ++i)
    {
      const double c[3] = { b[i & 1], b[2 + ((i >> 1) & 1)], b[4 + ((i >> 2) & 1)] };
      const double d =
        (c[0] - pos[0]) * dop[0] + (c[1] - pos[1]) * dop[1] + (c[2] - pos[2]) * dop[2];
      this->DepthMin = std::min(this->DepthMin, d);
      this->DepthMax = std::max(this->DepthMax, d);
    }
    this->DepthMin = std::max(this->DepthMin, this->Near);
  }
  else
  {
    this->FrameModelSize = 1.0;
    this->DepthMin = this->Near;
    this->DepthMax = this->Far;
  }
  if (this->ModelSize > 0)
  {
    this->FrameModelSize = this->ModelSize;
  }
  this->ComputeScreenRect(r, w, h);
  // A pixel's size in model units at linear depth z, for the feature scale in pixels.
  if (cam->GetParallelProjection())
  {
    this->PixelWorld[0] = 2.0 * cam->GetParallelScale() / std::max(h, 1);
    this->PixelWorld[1] = 0.0;
  }
  else
  {
    const double t = 2.0 * std::tan(0.5 * vtkMath::RadiansFromDegrees(cam->GetViewAngle()));
    this->PixelWorld[0] = 0.0;
    this->PixelWorld[1] = t / std::max(cam->GetUseHorizontalViewAngle() ? w : h, 1);
  }

  // Shaders without the cut-surface work when no visible actor draws cut surfaces.
  int cuts = 0;
  vtkPropCollection* props = r->GetViewProps();
  vtkCollectionSimpleIterator pit;
  props->InitTraversal(pit);
  // Part tags 1..255 in the order of the props (the same every frame for the same scene).
  this->PartTags.clear();
  while (vtkProp* prop = props->GetNextProp(pit))
  {
    vtkInformation* keys = prop->GetVisibility() ? prop->GetPropertyKeys() : nullptr;
    cuts = cuts || (keys && keys->Has(CUT_SURFACE()) && keys->Get(CUT_SURFACE()));
    this->PartTags[prop] = 1 + static_cast<int>(this->PartTags.size() % 255);
  }
  // The feature shader without the feature scale's work when there is none; the normal
  // buffer's mipmaps only then.
  const int scaled = this->Style.FeatureScale.Enabled && this->FeatureScale > 0 ? 1 : 0;
  if (scaled != this->QuadScaled)
  {
    delete this->FeatureQuad;
    this->FeatureQuad = nullptr;
    this->QuadScaled = scaled;
    this->NormalTexture->SetMinificationFilter(
      scaled ? vtkTextureObject::LinearMipmapNearest : vtkTextureObject::Nearest);
  }
  if (cuts != this->QuadCuts)
  {
    delete this->FeatureQuad;
    this->FeatureQuad = nullptr;
    delete this->CompositeQuad;
    this->CompositeQuad = nullptr;
    this->QuadCuts = cuts;
  }

  // The G-buffer starts at (0, 0), whatever this renderer's origin in the window.
  ostate->vtkglViewport(0, 0, w, h);
  ostate->vtkglScissor(0, 0, w, h);
  this->RenderGBuffer(s, w, h);

  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  // The intermediate images start at (0, 0) whatever the renderer's origin. Each is cleared
  // whole to "nothing here" (a clear is a memset on llvmpipe) and its shader runs only inside
  // the screen rectangle of the visible props, widened by the search radius: outside it there
  // is no geometry, hence no feature, and nothing the composite would change.
  vtkOpenGLState::ScopedglEnableDisable ssaver(ostate, GL_SCISSOR_TEST);
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  const int* rc = this->Rect;
  const bool needRows = this->Style.EdgeShadows.Enabled || this->Style.EdgeShading.Enabled;
  this->PostBuffer->SaveCurrentBindingsAndBuffers();
  this->PostBuffer->Bind();
  this->PostBuffer->AddColorAttachment(0, this->FeatureTexture);
  this->PostBuffer->ActivateDrawBuffers(1);
  this->PostBuffer->StartNonOrtho(w, h);
  const float noFeature[4] = { 0.0f, 1e30f, 0.0f, 0.0f };
  ostate->vtkglScissor(0, 0, w, h);
  glClearBufferfv(GL_COLOR, 0, noFeature);
  ostate->vtkglScissor(rc[0], rc[1], rc[2] - rc[0], rc[3] - rc[1]);
  // Only where the scene drew: the scene's depth, copied (the pass reads the original), is the
  // depth buffer, and the quad lies at depth 1 and passes where the scene is nearer. llvmpipe
  // then skips the background blocks before running the shader.
  this->PostBuffer->AddDepthAttachment(this->DepthCopy);
  ostate->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, this->GBuffer->GetFBOIndex());
  ostate->vtkglBlitFramebuffer(
    rc[0], rc[1], rc[2], rc[3], rc[0], rc[1], rc[2], rc[3], GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  ostate->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, this->PostBuffer->GetFBOIndex());
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_GREATER);
  ostate->vtkglDepthMask(GL_FALSE);
  glDepthRange(1.0, 1.0);
  bool ok = this->RenderQuad(renWin, this->FeatureQuad, FeatureQuadKind);
  glDepthRange(0.0, 1.0);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDepthMask(GL_TRUE);
  this->PostBuffer->RemoveDepthAttachment();
  if (ok && needRows)
  {
    const int pw = (w + 3) / 4;
    this->PostBuffer->AddColorAttachment(0, this->PackedTexture);
    this->PostBuffer->ActivateDrawBuffers(1);
    this->PostBuffer->StartNonOrtho(pw, h);
    const float noSearch[4] = { 1e30f, 1e30f, 1e30f, 1e30f };
    ostate->vtkglScissor(0, 0, pw, h);
    glClearBufferfv(GL_COLOR, 0, noSearch);
    ostate->vtkglScissor(rc[0] / 4, rc[1], (rc[2] + 3) / 4 - rc[0] / 4, rc[3] - rc[1]);
    ok = this->RenderQuad(renWin, this->PackQuad, PackQuadKind);
  }
  this->PostBuffer->UnBind();
  this->PostBuffer->RestorePreviousBindingsAndBuffers();
  if (ok && needRows)
  {
    const int tw = (w + TileSize - 1) / TileSize, th = (h + TileSize - 1) / TileSize;
    const int t0 = rc[0] / TileSize, t1 = rc[1] / TileSize;
    const int t2 = (rc[2] + TileSize - 1) / TileSize, t3 = (rc[3] + TileSize - 1) / TileSize;
    const float noTile[4] = { 1e30f, 0.0f, 0.0f, 0.0f };
    this->TileBuffer->SaveCurrentBindingsAndBuffers();
    this->TileBuffer->Bind();
    this->TileBuffer->AddColorAttachment(0, this->TileTexture);
    this->TileBuffer->ActivateDrawBuffers(1);
    this->TileBuffer->StartNonOrtho(tw, th);
    ostate->vtkglScissor(0, 0, tw, th);
    glClearBufferfv(GL_COLOR, 0, noTile);
    ostate->vtkglScissor(t0, t1, t2 - t0, t3 - t1);
    ok = this->RenderQuad(renWin, this->TileQuad, TileQuadKind);
    this->TileBuffer->AddColorAttachment(0, this->DilatedTileTexture);
    this->TileBuffer->ActivateDrawBuffers(1);
    ostate->vtkglScissor(0, 0, tw, th);
    glClearBufferfv(GL_COLOR, 0, noTile);
    ostate->vtkglScissor(t0, t1, t2 - t0, t3 - t1);
    ok = ok && this->RenderQuad(renWin, this->DilateQuad, DilateQuadKind);
    this->TileBuffer->UnBind();
    this->TileBuffer->RestorePreviousBindingsAndBuffers();

    this->PostBuffer->SaveCurrentBindingsAndBuffers();
    this->PostBuffer->Bind();
    this->PostBuffer->AddColorAttachment(0, this->RowTexture);
    this->PostBuffer->RemoveColorAttachment(1);
    this->PostBuffer->ActivateDrawBuffers(1);
    this->PostBuffer->StartNonOrtho(w, h);
    const float noRow[4] = { 63.0f + 64.0f * 63.0f, 0.0f, 1e4f, 1e30f };
    ostate->vtkglScissor(0, 0, w, h);
    glClearBufferfv(GL_COLOR, 0, noRow);
    ostate->vtkglScissor(rc[0], rc[1], rc[2] - rc[0], rc[3] - rc[1]);
    ok = ok && this->RenderQuad(renWin, this->RowQuad, RowQuadKind);
    this->PostBuffer->UnBind();
    this->PostBuffer->RestorePreviousBindingsAndBuffers();
  }
  if (!ok)
  {
    return;
  }

  // Composite into the renderer's framebuffer, with the scene's depth.
  ostate->vtkglViewport(x, y, w, h);
  ostate->vtkglScissor(x, y, w, h);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_ALWAYS);
  ostate->vtkglDepthMask(GL_TRUE);
  ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  // A plain background is a clear (cheap on every driver); the composite then skips it. The
  // scissor keeps the clear inside this renderer's viewport.
  this->CopyBackground = r->GetGradientBackground() || r->GetTexturedBackground() ? 1 : 0;
  ostate->vtkglClearColor(static_cast<float>(this->Background[0]),
    static_cast<float>(this->Background[1]), static_cast<float>(this->Background[2]),
    static_cast<float>(r->GetBackgroundAlpha()));
  ostate->vtkglClearDepth(1.0);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (this->CopyBackground == 0)
  {
    ostate->vtkglScissor(x + rc[0], y + rc[1], rc[2] - rc[0], rc[3] - rc[1]);
  }
  this->RenderQuad(renWin, this->CompositeQuad, CompositeQuadKind);
  ostate->vtkglDepthFunc(GL_LEQUAL);
  ostate->vtkglScissor(x, y, w, h); // the overlay draws anywhere in the viewport
  if (this->Style.Antialias)
  {
    // The renderer's UseFXAA is not applied when a pass is installed: the picture, before
    // the overlay (labels stay crisp). Reads this viewport of the framebuffer, writes it back.
    if (!this->FXAA)
    {
      this->FXAA = vtkOpenGLFXAAFilter::New();
    }
    this->FXAA->Execute(static_cast<vtkOpenGLRenderer*>(r));
  }

  vtkRenderStepsPass* steps = vtkRenderStepsPass::SafeDownCast(this->DelegatePass);
  if (steps && steps->GetOverlayPass())
  {
    ostate->vtkglEnable(GL_BLEND);
    steps->GetOverlayPass()->Render(s);
    this->NumberOfRenderedProps += steps->GetOverlayPass()->GetNumberOfRenderedProps();
  }
  vtkOpenGLCheckErrorMacro("failed after Render");
}

bool vtkCwIllustrationPass::PreReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp*)
{
  if (vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::Light::Dec",
      "//VTK::Light::Dec\nuniform float cwCutSurface;\nuniform float cwPartTag;\n", false);
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::Light::Impl",
      "//VTK::Light::Impl\n  //VTK::CwIllustration::Impl\n", false);
  }
  return true;
}

bool vtkCwIllustrationPass::PostReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp*)
{
  if (vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    // The mapper's (two-sided, normalised) view-space normal when it has one.
    const bool hasNormal = fragmentShader.find("normalVCVSOutput") != std::string::npos;
    vtkShaderProgram::Substitute(fragmentShader, "  //VTK::CwIllustration::Impl",
      hasNormal ? "  gl_FragData[1] = vec4(normalize(normalVCVSOutput).xy * 0.5 + 0.5, "
                  "cwCutSurface, cwPartTag);\n"
                : "  gl_FragData[1] = vec4(0.5, 0.5, cwCutSurface, cwPartTag);\n",
      false);
  }
  return true;
}

bool vtkCwIllustrationPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop, vtkOpenGLVertexArrayObject*)
{
  if (vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    this->GBuffer->ActivateDrawBuffers(2);
    if (program && program->IsUniformUsed("cwCutSurface"))
    {
      vtkInformation* keys = prop ? prop->GetPropertyKeys() : nullptr;
      const int cut = keys && keys->Has(CUT_SURFACE()) ? keys->Get(CUT_SURFACE()) : 0;
      const int target = keys && keys->Has(TARGET()) ? keys->Get(TARGET()) : 0;
      program->SetUniformf("cwCutSurface", (cut ? 0.75f : 0.0f) + (target ? 0.25f : 0.0f));
    }
    if (program && program->IsUniformUsed("cwPartTag"))
    {
      auto tag = this->PartTags.find(prop);
      program->SetUniformf("cwPartTag", tag == this->PartTags.end() ? 0.0f : tag->second / 255.0f);
    }
  }
  else
  {
    this->GBuffer->ActivateDrawBuffers(1);
  }
  return true;
}

void vtkCwIllustrationPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w);
  delete this->FeatureQuad;
  this->FeatureQuad = nullptr;
  this->QuadScaled = -1; // the normal texture's filter is set again with it
  delete this->PackQuad;
  this->PackQuad = nullptr;
  delete this->RowQuad;
  this->RowQuad = nullptr;
  delete this->TileQuad;
  this->TileQuad = nullptr;
  delete this->DilateQuad;
  this->DilateQuad = nullptr;
  delete this->CompositeQuad;
  this->CompositeQuad = nullptr;
  Release(this->GBuffer);
  Release(this->PostBuffer);
  Release(this->TileBuffer);
  Release(this->TileTexture);
  Release(this->DilatedTileTexture);
  Release(this->ColorTexture);
  Release(this->NormalTexture);
  Release(this->DepthTexture);
  Release(this->DepthCopy);
  Release(this->FeatureTexture);
  Release(this->RowTexture);
  Release(this->PackedTexture);
  if (this->FXAA)
  {
    this->FXAA->ReleaseGraphicsResources();
    Release(this->FXAA);
  }
}
