// The fragment measurement of the occlusion graph (cwFragmentBuffer.h): analytic coverage and
// depth, the fill rule on shared edges, near-plane clipping, and the occlusion graph of
// nested shells computed from it (three layers, edges only between neighbours).
#include "cwFragmentBuffer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
cw::CameraParameters LookDownZ(double distance, double viewAngle = 90.0)
{
  cw::CameraParameters c;
  c.Position = { { 0, 0, distance } };
  c.FocalPoint = { { 0, 0, 0 } };
  c.ViewUp = { { 0, 1, 0 } };
  c.ViewAngle = viewAngle;
  return c;
}

cw::FragmentBufferParameters Size(int w, int h, int threads = 0)
{
  cw::FragmentBufferParameters p;
  p.Width = w;
  p.Height = h;
  p.Threads = threads;
  return p;
}

/// An axis-aligned square [x0, x1] x [y0, y1] at height z as two triangles.
cw::RasterMesh Square(double x0, double x1, double y0, double y1, double z)
{
  cw::RasterMesh m;
  m.Points = { { { x0, y0, z } }, { { x1, y0, z } }, { { x1, y1, z } }, { { x0, y1, z } } };
  m.Triangles = { { { 0, 1, 2 } }, { { 0, 2, 3 } } };
  return m;
}

/// A UV sphere of radius r about the origin, triangles wound either way.
cw::RasterMesh Sphere(double r, int rings = 24, int segments = 48)
{
  cw::RasterMesh m;
  for (int i = 0; i <= rings; ++i)
  {
    const double theta = M_PI * i / rings;
    for (int j = 0; j < segments; ++j)
    {
      const double phi = 2 * M_PI * j / segments;
      m.Points.push_back({ { r * std::sin(theta) * std::cos(phi),
        r * std::sin(theta) * std::sin(phi), r * std::cos(theta) } });
    }
  }
  for (int i = 0; i < rings; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      const int a = i * segments + j, b = i * segments + (j + 1) % segments;
      const int c = a + segments, d = b + segments;
      m.Triangles.push_back({ { a, b, d } });
      m.Triangles.push_back({ { a, d, c } });
    }
  }
  return m;
}
} // namespace

TEST(FragmentBuffer, SquareCoversTheProjectedPixelsExactly)
{
  // 90 degrees, distance 2: the square of half-side 1 at z = 0 spans NDC [-0.5, 0.5], i.e.
  // window [25, 75] of 100 pixels: the centres 25.5 ... 74.5, 50 x 50 pixels.
  const cw::FragmentBuffer b({ Square(-1, 1, -1, 1, 0) }, LookDownZ(2.0), Size(100, 100));
  EXPECT_EQ(b.CoveredPixels()[0], 2500);
  EXPECT_EQ(b.NumberOfFragments(), 2500u);
  const std::vector<char> all = { 1 };
  const cw::PartIndexImage img = b.Render(all);
  EXPECT_EQ(img.Ids[25 * 100 + 25], 0);
  EXPECT_EQ(img.Ids[74 * 100 + 74], 0);
  EXPECT_EQ(img.Ids[24 * 100 + 50], -1);
  EXPECT_EQ(img.Ids[50 * 100 + 75], -1);
  // Depth along the view direction: 2 everywhere on the square.
  for (size_t f = 0; f < b.NumberOfFragments(); ++f)
  {
    EXPECT_NEAR(b.FragmentDepth()[f], 2.0, 1e-5);
  }
}

TEST(FragmentBuffer, NonSquareImageUsesVerticalViewAngle)
{
  // 200 x 100: the vertical angle is 90 degrees, the horizontal wider; the square spans
  // y window [25, 75] and x window [75, 125].
  const cw::FragmentBuffer b({ Square(-1, 1, -1, 1, 0) }, LookDownZ(2.0), Size(200, 100));
  EXPECT_EQ(b.CoveredPixels()[0], 2500);
  const cw::PartIndexImage img = b.Render({ 1 });
  EXPECT_EQ(img.Ids[25 * 200 + 75], 0);
  EXPECT_EQ(img.Ids[25 * 200 + 74], -1);
  EXPECT_EQ(img.Ids[25 * 200 + 124], 0);
  EXPECT_EQ(img.Ids[25 * 200 + 125], -1);
}

TEST(FragmentBuffer, SharedEdgesGiveEachPixelToExactlyOneTriangle)
{
  // A fan of thin triangles about a centre, each its own part, at random sizes: with the
  // top-left rule, no pixel is covered by two of them and none of the union is missed.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(0.5, 1.5);
  const int k = 37;
  std::vector<cw::RasterMesh> fan(k);
  cw::RasterMesh whole;
  whole.Points.push_back({ { 0.013, -0.021, 0 } });
  std::vector<double> r(k);
  for (int i = 0; i < k; ++i)
  {
    r[i] = radius(rng);
    const double a = 2 * M_PI * i / k;
    whole.Points.push_back({ { r[i] * std::cos(a), r[i] * std::sin(a), 0.0 } });
  }
  for (int i = 0; i < k; ++i)
  {
    const int p = 1 + i, q = 1 + (i + 1) % k;
    fan[i].Points = { whole.Points[0], whole.Points[p], whole.Points[q] };
    fan[i].Triangles = { { { 0, 1, 2 } } };
    whole.Triangles.push_back({ { 0, p, q } });
  }
  const cw::FragmentBuffer parts(fan, LookDownZ(3.0, 60.0), Size(257, 193));
  const cw::FragmentBuffer one({ whole }, LookDownZ(3.0, 60.0), Size(257, 193));
  long sum = 0;
  for (long c : parts.CoveredPixels())
  {
    sum += c;
  }
  EXPECT_EQ(sum, one.CoveredPixels()[0]);
  EXPECT_GT(sum, 5000);
  for (size_t px = 0; px + 1 < 257u * 193u; ++px)
  {
    ASSERT_LE(parts.End(px) - parts.Begin(px), 1u) << "pixel " << px << " covered twice";
  }
}

TEST(FragmentBuffer, ADiagonalThroughPixelCentresBelongsToOneSide)
{
  // The square of the first test split along its diagonal into two parts: the diagonal runs
  // from window (25, 25) to (75, 75), through 50 pixel centres; each goes to one triangle.
  cw::RasterMesh lower, upper;
  lower.Points = { { { -1, -1, 0 } }, { { 1, -1, 0 } }, { { 1, 1, 0 } } };
  lower.Triangles = { { { 0, 1, 2 } } };
  upper.Points = { { { -1, -1, 0 } }, { { 1, 1, 0 } }, { { -1, 1, 0 } } };
  upper.Triangles = { { { 0, 1, 2 } } };
  const cw::FragmentBuffer b({ lower, upper }, LookDownZ(2.0), Size(100, 100));
  const std::vector<long> c = b.CoveredPixels();
  EXPECT_EQ(c[0] + c[1], 2500);
  EXPECT_EQ(std::abs(c[0] - c[1]), 50); // 1225 strictly on each side, the diagonal's 50 to one
  EXPECT_EQ(b.NumberOfFragments(), 2500u);
}

TEST(FragmentBuffer, DepthIsPerspectiveCorrect)
{
  // A plane tilted about x: z = 0.8 y. Per pixel the stored depth is the depth (along the view
  // direction) of the ray-plane intersection through the pixel centre.
  cw::RasterMesh plane;
  plane.Points = { { { -1, -1, -0.8 } }, { { 1, -1, -0.8 } }, { { 1, 1, 0.8 } },
    { { -1, 1, 0.8 } } };
  plane.Triangles = { { { 0, 1, 2 } }, { { 0, 2, 3 } } };
  const double distance = 4.0, angle = 50.0;
  const int w = 64, h = 48;
  const cw::FragmentBuffer b({ plane }, LookDownZ(distance, angle), Size(w, h));
  const double t = std::tan(0.5 * angle * M_PI / 180.0), aspect = double(w) / h;
  int checked = 0;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const size_t k = static_cast<size_t>(y) * w + x;
      if (b.End(k) == b.Begin(k))
      {
        continue;
      }
      // Ray direction (dx, dy, -1) in view coordinates; a point at depth s: (s dx, s dy,
      // distance - s) in world coordinates; on the plane distance - s = 0.8 s dy.
      const double dx = ((x + 0.5) / w * 2 - 1) * t * aspect;
      const double dy = ((y + 0.5) / h * 2 - 1) * t;
      const double s = distance / (1.0 + 0.8 * dy);
      EXPECT_NEAR(b.FragmentDepth()[b.Begin(k)], s, 1e-5 * s) << x << "," << y;
      (void)dx;
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
}

TEST(FragmentBuffer, NearestFirstAndRenderOfASubset)
{
  // Three squares stacked along the view, smaller towards the camera.
  const cw::FragmentBuffer b(
    { Square(-1, 1, -1, 1, 0), Square(-0.5, 0.5, -0.5, 0.5, 0.5), Square(-0.2, 0.2, -0.2, 0.2, 1) },
    LookDownZ(3.0), Size(120, 120));
  const size_t centre = 60 * 120 + 60;
  ASSERT_EQ(b.End(centre) - b.Begin(centre), 3u);
  EXPECT_EQ(b.FragmentPart()[b.Begin(centre)], 2);
  EXPECT_EQ(b.FragmentPart()[b.Begin(centre) + 2], 0);
  EXPECT_EQ(b.Render({ 1, 1, 1 }).Ids[centre], 2);
  EXPECT_EQ(b.Render({ 1, 1, 0 }).Ids[centre], 1);
  EXPECT_EQ(b.Render({ 1, 0, 0 }).Ids[centre], 0);
  EXPECT_EQ(b.Render({ 0, 0, 0 }).Ids[centre], -1);
}

TEST(FragmentBuffer, TrianglesCrossingTheCameraPlaneAreClipped)
{
  // A floor reaching behind the camera: only its part in front is drawn, the lower half of
  // the image (a camera at height 1 looking along -z sees the floor y = 0 below the horizon).
  cw::RasterMesh floor;
  floor.Points = { { { -100, -1, -100 } }, { { 100, -1, -100 } }, { { 100, -1, 100 } },
    { { -100, -1, 100 } } };
  floor.Triangles = { { { 0, 1, 2 } }, { { 0, 2, 3 } } };
  cw::CameraParameters c;
  c.Position = { { 0, 0, 0 } };
  c.FocalPoint = { { 0, 0, -1 } };
  c.ViewUp = { { 0, 1, 0 } };
  c.ViewAngle = 60.0;
  const cw::FragmentBuffer b({ floor }, c, Size(80, 60));
  const cw::PartIndexImage img = b.Render({ 1 });
  for (int x = 0; x < 80; ++x)
  {
    EXPECT_EQ(img.Ids[0 * 80 + x], 0);   // bottom row: floor
    EXPECT_EQ(img.Ids[59 * 80 + x], -1); // top row: sky
  }
}

TEST(FragmentBuffer, ThreadsDoNotChangeTheResult)
{
  std::vector<cw::RasterMesh> parts = { Sphere(1.0), Sphere(0.6), Square(-2, 2, -2, 2, -1.5) };
  const cw::FragmentBuffer one(parts, LookDownZ(4.0, 40.0), Size(150, 110, 1));
  const cw::FragmentBuffer four(parts, LookDownZ(4.0, 40.0), Size(150, 110, 4));
  EXPECT_EQ(one.FragmentPart(), four.FragmentPart());
  EXPECT_EQ(one.FragmentDepth(), four.FragmentDepth());
}

TEST(FragmentBuffer, NestedShellsGiveThreeLayersAndNeighbourEdges)
{
  // Three concentric spheres seen from outside: the outer occludes the middle, the middle the
  // inner; the outer does not occlude the inner directly (the middle intervenes).
  cw::CameraParameters c = LookDownZ(5.0, 40.0);
  c.Position = { { 1.0, 2.0, 4.5 } };
  cw::FragmentVisibility m({ Sphere(0.4), Sphere(1.5), Sphere(0.9) }, c, Size(128, 128));
  const cw::OcclusionGraph g = cw::ComputeOcclusionGraph(m);
  ASSERT_EQ(g.Layers.size(), 3u);
  EXPECT_EQ(g.Layers[0], std::vector<int>{ 1 });
  EXPECT_EQ(g.Layers[1], std::vector<int>{ 2 });
  EXPECT_EQ(g.Layers[2], std::vector<int>{ 0 });
  ASSERT_EQ(g.Edges.size(), 2u);
  EXPECT_EQ(g.Edges[0].Occluder, 1);
  EXPECT_EQ(g.Edges[0].Occluded, 2);
  EXPECT_EQ(g.Edges[1].Occluder, 2);
  EXPECT_EQ(g.Edges[1].Occluded, 0);
  // Each inner sphere is wholly visible once the outer ones are gone.
  EXPECT_DOUBLE_EQ(g.VisibilityRatio[0], 1.0);
  EXPECT_DOUBLE_EQ(g.VisibilityRatio[2], 1.0);
}

TEST(FragmentBuffer, EmptyAndDegenerateInput)
{
  const cw::FragmentBuffer none({}, LookDownZ(2.0), Size(10, 10));
  EXPECT_EQ(none.NumberOfFragments(), 0u);
  cw::RasterMesh bad;
  bad.Points = { { { 0, 0, 0 } }, { { 1, 0, 0 } }, { { 2, 0, 0 } } };
  bad.Triangles = { { { 0, 1, 2 } }, { { 0, 1, 7 } }, { { -1, 0, 1 } } }; // collinear, bad ids
  const cw::FragmentBuffer b({ bad, cw::RasterMesh{} }, LookDownZ(2.0), Size(10, 10));
  EXPECT_EQ(b.NumberOfFragments(), 0u);
  EXPECT_EQ(b.CoveredPixels(), (std::vector<long>{ 0, 0 }));
  // A huge triangle (far beyond the window) covers the whole window; no overflow.
  cw::RasterMesh huge;
  huge.Points = { { { -1e15, -1e15, 0 } }, { { 1e15, -1e15, 0 } }, { { 0, 1e15, 0 } } };
  huge.Triangles = { { { 0, 1, 2 } } };
  EXPECT_EQ(cw::FragmentBuffer({ huge }, LookDownZ(2.0), Size(10, 10)).CoveredPixels()[0], 100);
}
