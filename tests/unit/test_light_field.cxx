// The light field descriptor (Chen et al. 2003; issue 22 item 1): the dodecahedron's 60
// rotations and their view permutations, Zernike moments of a disk (analytic) and the rotation
// and mirror invariance of their magnitudes, the light field distance (0 to itself, ~0 to the
// model turned by a dodecahedral rotation, not ~0 turned otherwise), a chair nearer a chair than
// a table, and the errors of empty input; the index stores light fields (optional: an index
// without them opens and searches) and SearchShapeWithLightField ranks by both descriptors.
#include "cwBoxMesh.h"
#include "cwLightField.h"
#include "cwLightFieldSearch.h"
#include "cwSearchTestShapes.h"
#include "cwShapeIndex.h"
#include "cwShapeSearchModel.h"
#include "cwSsdDescriptor.h"
#include "cwTestUtil.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace
{

using Box = std::array<double, 6>; // x0 y0 z0 x1 y1 z1
using Vec = std::array<double, 3>;

// Points on the faces of boxes at a spacing (a dense surface sampling).
std::vector<Vec> BoxSurfacePoints(const std::vector<Box>& boxes, double spacing)
{
  std::vector<Vec> p;
  for (const auto& b : boxes)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      for (int side = 0; side < 2; ++side)
      {
        const double fixed = side ? b[axis + 3] : b[axis];
        for (double s = b[a1]; s <= b[a1 + 3] + 1e-9; s += spacing)
        {
          for (double t = b[a2]; t <= b[a2 + 3] + 1e-9; t += spacing)
          {
            Vec v{};
            v[axis] = fixed;
            v[a1] = s;
            v[a2] = t;
            p.push_back(v);
          }
        }
      }
    }
  }
  return p;
}

std::vector<Vec> Rotated(const std::vector<Vec>& points, const std::array<double, 9>& g)
{
  std::vector<Vec> out;
  for (const auto& p : points)
  {
    out.push_back({ g[0] * p[0] + g[1] * p[1] + g[2] * p[2],
      g[3] * p[0] + g[4] * p[1] + g[5] * p[2], g[6] * p[0] + g[7] * p[1] + g[8] * p[2] });
  }
  return out;
}

// An asymmetric model about its centre, about 40 units across: a slab, a post, an arm.
const std::vector<Box> Asymmetric = { { -18, -10, -4, 18, 10, 0 }, { 8, 2, 0, 14, 8, 16 },
  { -18, -10, 0, -12, 0, 6 } };

cw::LightField FieldOfMesh(const cw::SurfaceMesh& m)
{
  const auto normalization = cw::ComputeSsdNormalization(m);
  const auto raster = cw::RasterizeSurface(m, normalization);
  return cw::ComputeLightField(raster.Boundary, raster.GridSize);
}

// A chair: seat, back, four legs (sizes in units of the seat's side).
std::vector<Box> Chair(double seat, double back, double leg, double thick)
{
  std::vector<Box> b = { { 0, 0, 0, seat, seat, thick }, { 0, 0, thick, seat, thick, back } };
  for (int i = 0; i < 4; ++i)
  {
    const double x = i & 1 ? seat - thick : 0, y = i & 2 ? seat - thick : 0;
    b.push_back({ x, y, -leg, x + thick, y + thick, 0 });
  }
  return b;
}

std::vector<Box> Table(double w, double d, double leg, double thick)
{
  std::vector<Box> b = { { 0, 0, 0, w, d, thick } };
  for (int i = 0; i < 4; ++i)
  {
    const double x = i & 1 ? w - thick : 0, y = i & 2 ? d - thick : 0;
    b.push_back({ x, y, -leg, x + thick, y + thick, 0 });
  }
  return b;
}

} // namespace

TEST(LightField, SixtyDodecahedralRotationsPermuteTheTenViews)
{
  const auto& rotations = cw::DodecahedronRotations();
  const auto& permutations = cw::DodecahedronViewPermutations();
  ASSERT_EQ(rotations.size(), 60u);
  ASSERT_EQ(permutations.size(), 60u);
  for (int k = 0; k < 9; ++k)
  {
    EXPECT_NEAR(rotations[0][k], k % 4 == 0 ? 1.0 : 0.0, 1e-12); // the identity first
  }
  std::set<std::array<long, 9>> distinct;
  for (const auto& g : rotations)
  {
    // Orthonormal, determinant +1.
    for (int r = 0; r < 3; ++r)
    {
      for (int s = 0; s < 3; ++s)
      {
        double dot = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          dot += g[3 * r + k] * g[3 * s + k];
        }
        EXPECT_NEAR(dot, r == s ? 1.0 : 0.0, 1e-12);
      }
    }
    const double det = g[0] * (g[4] * g[8] - g[5] * g[7]) - g[1] * (g[3] * g[8] - g[5] * g[6]) +
      g[2] * (g[3] * g[7] - g[4] * g[6]);
    EXPECT_NEAR(det, 1.0, 1e-12);
    std::array<long, 9> key{};
    for (int k = 0; k < 9; ++k)
    {
      key[k] = std::lround(g[k] * 1e6);
    }
    distinct.insert(key);
  }
  EXPECT_EQ(distinct.size(), 60u);
  // Each a permutation of the 10 views.
  for (const auto& p : permutations)
  {
    std::set<int> seen(p.begin(), p.end());
    EXPECT_EQ(seen.size(), 10u);
  }
  // The 10 directions are unit vectors, no two parallel.
  const auto& d = cw::LightFieldDirections();
  for (int v = 0; v < cw::LightFieldViews; ++v)
  {
    EXPECT_NEAR(d[v][0] * d[v][0] + d[v][1] * d[v][1] + d[v][2] * d[v][2], 1.0, 1e-12);
    for (int w = 0; w < v; ++w)
    {
      EXPECT_LT(std::abs(d[v][0] * d[w][0] + d[v][1] * d[w][1] + d[v][2] * d[w][2]), 0.99);
    }
  }
}

TEST(LightField, ZernikeMomentsOfACentredDiskAreAnalytic)
{
  // A centred disk of radius r (unit disk = the image's): Z_nm = 0 for m != 0,
  // Z_00 = r^2, Z_20 = 3 r^4 - 3 r^2, Z_40 = 10 r^6 - 15 r^4 + 5 r^2 (from the integral of
  // (n + 1) / pi R_n0(rho) 2 pi rho d rho over [0, r]).
  const int S = 256;
  const double r = 0.6;
  std::vector<std::uint8_t> image(S * S, 0);
  for (int j = 0; j < S; ++j)
  {
    for (int i = 0; i < S; ++i)
    {
      const double x = (i + 0.5 - S / 2.0) / (S / 2.0), y = (j + 0.5 - S / 2.0) / (S / 2.0);
      image[j * S + i] = x * x + y * y <= r * r ? 1 : 0;
    }
  }
  const auto z = cw::ZernikeMoments(image, S);
  ASSERT_EQ(z.size(), static_cast<std::size_t>(cw::ZernikeCoefficients));
  // (n, m) order: (0,0) (1,1) (2,0) (2,2) (3,1) (3,3) (4,0) ...
  EXPECT_NEAR(z[0].real(), r * r, 2e-3);
  EXPECT_NEAR(z[2].real(), 3 * std::pow(r, 4) - 3 * r * r, 5e-3);
  EXPECT_NEAR(z[6].real(), 10 * std::pow(r, 6) - 15 * std::pow(r, 4) + 5 * r * r, 1e-2);
  for (int k : { 1, 3, 4, 5, 7, 8 })
  {
    EXPECT_LT(std::abs(z[k]), 2e-3) << "coefficient " << k;
  }
  // The full disk: Z_00 = 1 and every other moment ~0 (orthogonality to V_00).
  std::vector<std::uint8_t> full(S * S, 1);
  const auto f = cw::ZernikeMoments(full, S);
  EXPECT_NEAR(f[0].real(), 1.0, 2e-3);
  for (int k = 1; k < cw::ZernikeCoefficients; ++k)
  {
    EXPECT_LT(std::abs(f[k]), 0.05) << "coefficient " << k;
  }
}

TEST(LightField, ZernikeMagnitudesAreRotationAndMirrorInvariant)
{
  // An off-centre L shape at 10 and 47 degrees: the moments change, their magnitudes do not,
  // to the pixel sampling of its edges (4.9% of the L1 norm at 64 pixels, 3.5% at 128, 1.3%
  // at 256). Mirrored (x -> -x, exact on the pixel grid) they do not change at all.
  const int S = 256;
  auto draw = [&](double angle, bool mirror)
  {
    std::vector<std::uint8_t> image(S * S, 0);
    const double c = std::cos(angle), s = std::sin(angle);
    for (int j = 0; j < S; ++j)
    {
      for (int i = 0; i < S; ++i)
      {
        double x = (i + 0.5 - S / 2.0) / (S / 2.0), y = (j + 0.5 - S / 2.0) / (S / 2.0);
        if (mirror)
        {
          x = -x;
        }
        const double u = c * x + s * y, v = -s * x + c * y; // turned back by angle
        const bool bar = u > -0.5 && u < 0.6 && v > -0.3 && v < -0.1;
        const bool post = u > 0.4 && u < 0.6 && v >= -0.1 && v < 0.5;
        image[j * S + i] = bar || post ? 1 : 0;
      }
    }
    return image;
  };
  const double ten = 10.0 * M_PI / 180.0;
  const auto a = draw(ten, false), b = draw(47.0 * M_PI / 180.0, false), m = draw(ten, true);
  const auto za = cw::ZernikeMoments(a, S), zb = cw::ZernikeMoments(b, S);
  const auto ma = cw::ZernikeMagnitudes(a, S), mb = cw::ZernikeMagnitudes(b, S),
             mm = cw::ZernikeMagnitudes(m, S);
  double total = 0.0, diff = 0.0, mirrorDiff = 0.0, momentDiff = 0.0;
  for (int k = 0; k < cw::ZernikeCoefficients; ++k)
  {
    total += ma[k];
    diff += std::abs(ma[k] - mb[k]);
    mirrorDiff += std::abs(ma[k] - mm[k]);
    momentDiff += std::abs(za[k] - zb[k]);
  }
  EXPECT_LT(diff, 0.02 * total);
  EXPECT_LT(mirrorDiff, 1e-5 * total);
  EXPECT_GT(momentDiff, 0.3 * total); // the moments themselves did turn
}

TEST(LightField, FourierDescriptorOfTheRadialSignature)
{
  // A centred disk: a constant signature, no harmonic. An off-centre L turned by 90 degrees
  // (exact on the pixel grid) and mirrored: the same magnitudes; an empty image: zeros.
  const int S = 128;
  std::vector<std::uint8_t> disk(S * S, 0), ell(S * S, 0), turned(S * S, 0), mirrored(S * S, 0);
  for (int j = 0; j < S; ++j)
  {
    for (int i = 0; i < S; ++i)
    {
      const double x = (i + 0.5 - S / 2.0) / (S / 2.0), y = (j + 0.5 - S / 2.0) / (S / 2.0);
      disk[j * S + i] = x * x + y * y <= 0.36 ? 1 : 0;
      ell[j * S + i] = (x > -0.5 && x < 0.6 && y > -0.3 && y < -0.1) ||
          (x > 0.4 && x < 0.6 && y >= -0.1 && y < 0.5)
        ? 1
        : 0;
    }
  }
  for (int j = 0; j < S; ++j)
  {
    for (int i = 0; i < S; ++i)
    {
      turned[i * S + (S - 1 - j)] = ell[j * S + i];
      mirrored[j * S + (S - 1 - i)] = ell[j * S + i];
    }
  }
  const auto d = cw::SilhouetteFourierDescriptor(disk, S);
  const auto a = cw::SilhouetteFourierDescriptor(ell, S);
  const auto b = cw::SilhouetteFourierDescriptor(turned, S);
  const auto m = cw::SilhouetteFourierDescriptor(mirrored, S);
  double sum = 0.0;
  for (int k = 0; k < cw::FourierCoefficients; ++k)
  {
    EXPECT_LT(d[k], 0.02) << k;
    EXPECT_NEAR(a[k], b[k], 1e-4) << k;
    EXPECT_NEAR(a[k], m[k], 1e-4) << k;
    sum += a[k];
  }
  EXPECT_GT(sum, 0.1); // the L is no disk
  for (float v : cw::SilhouetteFourierDescriptor(std::vector<std::uint8_t>(S * S, 0), S))
  {
    EXPECT_EQ(v, 0.0f);
  }
}

TEST(LightField, DistanceIsZeroToItselfAndUnderTheDodecahedralRotations)
{
  const auto points = BoxSurfacePoints(Asymmetric, 0.5);
  const cw::LightField a = cw::ComputeLightField(points);
  EXPECT_EQ(cw::LightFieldDistance(a, a), 0.0);
  // A different model, for scale.
  const cw::LightField other =
    cw::ComputeLightField(BoxSurfacePoints({ { -14, -14, -14, 14, 14, 14 } }, 0.5));
  const double apart = cw::LightFieldDistance(a, other);
  EXPECT_GT(apart, 0.0);
  EXPECT_NEAR(cw::LightFieldDistance(other, a), apart, 1e-9 * apart);
  double worst = 0.0;
  for (const auto& g : cw::DodecahedronRotations())
  {
    const double d = cw::LightFieldDistance(a, cw::ComputeLightField(Rotated(points, g)));
    worst = std::max(worst, d);
  }
  EXPECT_LT(worst, 0.1 * apart);
  // Turned by a rotation that is no symmetry of the dodecahedron (30 degrees about (1, 2, 3)):
  // the views see other silhouettes.
  const double angle = 30.0 * M_PI / 180.0, c = std::cos(angle), s = std::sin(angle);
  const double n = std::sqrt(14.0), x = 1 / n, y = 2 / n, z = 3 / n;
  const std::array<double, 9> turn{ c + x * x * (1 - c), x * y * (1 - c) - z * s,
    x * z * (1 - c) + y * s, y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s,
    z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c) };
  EXPECT_GT(cw::LightFieldDistance(a, cw::ComputeLightField(Rotated(points, turn))), 2.0 * worst);
}

TEST(LightField, RotatedLightFieldsStartWithTheModelsOwn)
{
  const auto m = cwtest::Boxes(Chair(1.0, 1.2, 1.0, 0.1));
  const auto raster = cw::RasterizeSurface(m, cw::ComputeSsdNormalization(m));
  const auto own = cw::ComputeLightField(raster.Boundary, raster.GridSize);
  const auto fields = cw::ComputeRotatedLightFields(raster.Boundary, raster.GridSize, 4);
  ASSERT_EQ(fields.size(), 4u);
  EXPECT_EQ(fields[0], own);
  EXPECT_EQ(cw::LightFieldDistance(fields, own.data()), 0.0);
  EXPECT_GT(cw::LightFieldDistance(fields[1], own), 0.0); // a turned model's other views
  EXPECT_EQ(cw::ComputeRotatedLightFields(raster.Boundary, raster.GridSize, 4), fields); // fixed
  EXPECT_THROW(
    cw::ComputeRotatedLightFields(raster.Boundary, raster.GridSize, 0), std::invalid_argument);
}

TEST(LightField, AChairIsNearerAChairThanATable)
{
  const auto chair = FieldOfMesh(cwtest::Boxes(Chair(1.0, 1.2, 1.0, 0.1)));
  const auto otherChair = FieldOfMesh(cwtest::Boxes(Chair(1.1, 1.0, 0.9, 0.12)));
  const auto table = FieldOfMesh(cwtest::Boxes(Table(2.0, 1.2, 1.0, 0.1)));
  const double chairs = cw::LightFieldDistance(chair, otherChair);
  EXPECT_LT(chairs, cw::LightFieldDistance(chair, table));
  EXPECT_LT(chairs, cw::LightFieldDistance(otherChair, table));
}

TEST(LightField, EmptyInputIsAClearError)
{
  try
  {
    cw::ComputeLightField(std::vector<std::uint32_t>{}, 64);
    FAIL() << "an empty rasterization must throw";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cw::ComputeLightField(std::vector<Vec>{}), std::invalid_argument);
  cw::LightFieldParameters bad;
  bad.ImageSize = 4;
  EXPECT_THROW(
    cw::ComputeLightField(BoxSurfacePoints(Asymmetric, 1.0), bad), std::invalid_argument);
  EXPECT_THROW(cw::ZernikeMoments(std::vector<std::uint8_t>(10, 1), 64), std::invalid_argument);
  // An empty mesh fails already at the normalization, by its own error.
  EXPECT_THROW(cw::ComputeSsdNormalization(cw::SurfaceMesh{}), std::invalid_argument);
}

TEST(LightFieldIndex, StoredOptionalAndSearched)
{
  cwtest::TempDir tmp;
  const auto dir = tmp.Path / "models";
  cwtest::WriteBoxes(dir / "a.obj", cwtest::Seat);
  cwtest::WriteBoxes(dir / "b.obj", { { 0, 0, 0, 5, 0.6, 0.4 } });
  cwtest::WriteBoxes(dir / "c.obj", { { 0, 0, 0, 3, 1, 1 }, { 0, 1, 0, 1, 4, 1 } });
  cwtest::WriteBoxes(dir / "d.obj", { { 0, 0, 0, 3.4, 1, 1 }, { 0, 1, 0, 1, 4, 1 } });
  cw::ShapeIndexOptions o;
  o.Root = dir.string();
  o.Database = (tmp.Path / "db").string();
  o.Dimensions = 4;
  cw::BuildShapeIndex(o);
  auto without = o;
  without.Database = (tmp.Path / "old").string();
  without.LightField = false;
  cw::BuildShapeIndex(without);

  const cw::ShapeIndex index(o.Database), old(without.Database);
  ASSERT_EQ(index.Size(), 4u);
  ASSERT_TRUE(index.HasLightField());
  EXPECT_FALSE(old.HasLightField());
  // The stored light field is the one of the record's boundary voxels.
  for (std::size_t i = 0; i < index.Size(); ++i)
  {
    const auto g = index.Boundary(i);
    const auto f = cw::ComputeLightField(g.Voxels, g.GridSize);
    for (int k = 0; k < cw::LightFieldSize; ++k)
    {
      ASSERT_EQ(index.LightField(i)[k], f[k]) << i << " " << k;
    }
  }
  // Each model queried with its own grid comes first at 0; the ells are each other's second.
  for (std::size_t i = 0; i < index.Size(); ++i)
  {
    cw::LightFieldSearchOptions lf;
    lf.Top = 4;
    const auto r = cw::SearchShapeWithLightField(index, index.Grid(i), lf);
    ASSERT_EQ(r.size(), 4u);
    EXPECT_EQ(r[0].Index, i);
    EXPECT_NEAR(r[0].Distance, 0.0, 1e-9);
    for (std::size_t k = 1; k < r.size(); ++k)
    {
      EXPECT_LE(r[k - 1].Distance, r[k].Distance);
    }
    const std::string& model = index.Entries()[i].Model;
    if (model == "c.obj" || model == "d.obj")
    {
      EXPECT_EQ(index.Entries()[r[1].Index].Model, model == "c.obj" ? "d.obj" : "c.obj");
    }
  }
  // Weight 0: the SSD order of SearchShape (same candidates re-ranked exactly).
  cw::LightFieldSearchOptions ssdOnly;
  ssdOnly.Weight = 0.0;
  ssdOnly.Top = 4;
  ssdOnly.Context = false; // not scaled by the neighbourhood factors (cwNeighbourhoodScale.h)
  const auto a = cw::SearchShapeWithLightField(index, index.Grid(2), ssdOnly);
  const auto b = index.SearchShape(index.Grid(2), 4);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    EXPECT_EQ(a[k].Index, b[k].Index);
  }
  // The old index searches by SSD; asking it for light fields is a clear error.
  EXPECT_EQ(old.SearchShape(old.Grid(0), 1).at(0).Index, 0u);
  try
  {
    cw::SearchShapeWithLightField(old, old.Grid(0));
    FAIL() << "an index without light fields must throw";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("no light fields"), std::string::npos) << e.what();
  }
}

TEST(LightFieldIndex, PrunedCombinedReRankEqualsComputingEveryCandidate)
{
  // Eight models of boxes; each queried for its first 1..3 by SSD + light field, scaled by the
  // neighbourhood factors (cwNeighbourhoodScale.h) and not: the re-rank that skips candidates
  // by their SSD lower bound plus their light field term gives the models, flips and distances
  // of computing every candidate's exact SSD.
  cwtest::TempDir tmp;
  const auto dir = tmp.Path / "models";
  for (int i = 0; i < 8; ++i)
  {
    const double l = 2.0 + 0.45 * i, w = 0.5 + 0.15 * (i % 3);
    std::vector<std::array<double, 6>> boxes = { { 0, 0, 0, l, w, 0.4 } };
    if (i % 2)
    {
      boxes.push_back({ 0, w, 0, 0.5, 1.5 + 0.2 * i, 0.4 });
    }
    cwtest::WriteBoxes(dir / ("m" + std::to_string(i) + ".obj"), boxes);
  }
  cw::ShapeIndexOptions o;
  o.Root = dir.string();
  o.Database = (tmp.Path / "db").string();
  o.Dimensions = 6;
  cw::BuildShapeIndex(o);
  const cw::ShapeIndex index(o.Database);
  ASSERT_EQ(index.Size(), 8u);
  ASSERT_TRUE(index.HasNeighbourhood());
  for (std::size_t q = 0; q < index.Size(); ++q)
  {
    for (int top = 1; top <= 6; ++top)
    {
      cw::LightFieldSearchOptions lf;
      lf.Top = (top - 1) % 3 + 1;
      lf.Rerank = 8; // every model a candidate
      lf.Weight = 0.5 + 0.5 * lf.Top;
      lf.Context = top > 3;
      cw::LightFieldSearchScales scales;
      const auto got = cw::SearchShapeWithLightField(index, index.Grid(q), lf, &scales);
      ASSERT_EQ(scales.Context, lf.Context);
      const auto factor = [&](std::size_t i)
      { return lf.Context ? index.NeighbourhoodFactor(i) : 1.0; };
      // Every model's exact combined distance.
      const cw::SsdGrid query = index.QueryGrid(index.Grid(q));
      std::vector<cw::ShapeSearchResult> all;
      for (std::size_t i = 0; i < index.Size(); ++i)
      {
        const cw::FlipDistance d = cw::SsdDistance(query, index.Grid(i));
        all.push_back({ i,
          cw::CombineDistances(d.Distance, scales.SsdScale,
            cw::LightFieldDistance(scales.Query.data(), index.LightField(i)), scales.LfdScale,
            lf.Weight) *
            factor(i),
          d.Flip });
      }
      std::sort(all.begin(), all.end(),
        [](const cw::ShapeSearchResult& a, const cw::ShapeSearchResult& b)
        { return a.Distance < b.Distance || (a.Distance == b.Distance && a.Index < b.Index); });
      ASSERT_EQ(got.size(), static_cast<std::size_t>(lf.Top));
      // RerankExactly with the key on the worst possible candidate order (farthest first),
      // so that the first top computed are the farthest and the pruning has most to skip.
      std::vector<cw::ShapeSearchResult> reversed(all.rbegin(), all.rend());
      cw::ShapeIndex::RerankKey key;
      key.Divisor = scales.SsdScale;
      for (const auto& c : reversed)
      {
        key.Offset.push_back(cw::CombineDistances(0.0, 1.0,
          cw::LightFieldDistance(scales.Query.data(), index.LightField(c.Index)), scales.LfdScale,
          lf.Weight));
        if (lf.Context)
        {
          key.Factor.push_back(factor(c.Index));
        }
      }
      const auto keyed = index.RerankExactly(query, reversed, lf.Top, 1, &key);
      ASSERT_EQ(keyed.size(), static_cast<std::size_t>(lf.Top));
      for (int k = 0; k < lf.Top; ++k)
      {
        EXPECT_EQ(got[k].Index, all[k].Index) << "query " << q << ", top " << top << ", " << k;
        EXPECT_EQ(got[k].Distance, all[k].Distance) << "query " << q << ", " << k;
        EXPECT_EQ(got[k].Flip, all[k].Flip) << "query " << q << ", " << k;
        EXPECT_EQ(keyed[k].Index, all[k].Index) << "reversed: query " << q << ", " << k;
      }
    }
  }
  // A key of the wrong size, or a divisor that is not positive, is refused.
  const cw::SsdGrid query = index.QueryGrid(index.Grid(0));
  std::vector<cw::ShapeSearchResult> candidates = { { 1, 0.0, 0 }, { 2, 0.0, 0 } };
  cw::ShapeIndex::RerankKey key;
  key.Offset = { 0.0 };
  EXPECT_THROW(index.RerankExactly(query, candidates, 1, 1, &key), std::invalid_argument);
  key.Offset = { 0.0, 1.0 };
  key.Divisor = 0.0;
  EXPECT_THROW(index.RerankExactly(query, candidates, 1, 1, &key), std::invalid_argument);
  // Factors: none or one per candidate, each finite and > 0.
  key.Divisor = 1.0;
  key.Factor = { 1.0 };
  EXPECT_THROW(index.RerankExactly(query, candidates, 1, 1, &key), std::invalid_argument);
  key.Factor = { 1.0, 0.0 };
  EXPECT_THROW(index.RerankExactly(query, candidates, 1, 1, &key), std::invalid_argument);
  key.Factor = { 1.0, std::numeric_limits<double>::infinity() };
  EXPECT_THROW(index.RerankExactly(query, candidates, 1, 1, &key), std::invalid_argument);
  key.Factor = { 1.0, 2.0 };
  EXPECT_EQ(index.RerankExactly(query, candidates, 1, 1, &key).size(), 1u);
}
