// The cylindrical-extent descriptor (a PANORAMA-like prototype, issue 22 item 1;
// cwCylindricalExtent.h): the low Fourier magnitudes of a constant and of a cosine image
// (analytic) and their invariance to shifting and mirroring the angle and mirroring the height;
// one voxel's extent image; the descriptor unchanged by flipping any axis of the frame and its
// x and y blocks exchanged by a quarter turn about z; the distance; bad input.
#include "cwCylindricalExtent.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>

namespace
{
constexpr double Pi = 3.14159265358979323846;

std::uint32_t Voxel(int x, int y, int z, int n)
{
  return static_cast<std::uint32_t>(x + n * (y + n * z));
}

// An irregular set of boundary voxels in a 16^3 grid, and the same turned or flipped.
std::vector<std::uint32_t> Blob(int n, int turn, int flip)
{
  std::vector<std::uint32_t> v;
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> u(2, n - 3);
  for (int k = 0; k < 60; ++k)
  {
    int x = u(rng), y = u(rng), z = u(rng);
    if (turn) // a quarter turn about z: (x, y) -> (-y, x) about the centre
    {
      const int t = x;
      x = n - 1 - y;
      y = t;
    }
    x = flip & 1 ? n - 1 - x : x;
    y = flip & 2 ? n - 1 - y : y;
    z = flip & 4 ? n - 1 - z : z;
    v.push_back(Voxel(x, y, z, n));
  }
  return v;
}
} // namespace

TEST(CylindricalExtent, LowFourierMagnitudesOfAConstantAndACosine)
{
  const int H = 16, A = 32, F = 5;
  const std::vector<double> constant(H * A, 0.75);
  const auto c = cw::LowFourierMagnitudes(constant, H, A, F);
  ASSERT_EQ(c.size(), static_cast<std::size_t>(F * F));
  EXPECT_NEAR(c[0], 0.75, 1e-6);
  for (std::size_t k = 1; k < c.size(); ++k)
  {
    EXPECT_NEAR(c[k], 0.0, 1e-6) << k;
  }
  // cos(2 pi 3 a / A): |F(0, +-3)| = H A / 2, so (0, 3) is 1/2 and the rest 0.
  std::vector<double> cosine(H * A);
  for (int h = 0; h < H; ++h)
  {
    for (int a = 0; a < A; ++a)
    {
      cosine[h * A + a] = std::cos(2.0 * Pi * 3 * a / A);
    }
  }
  const auto m = cw::LowFourierMagnitudes(cosine, H, A, F);
  for (int u = 0; u < F; ++u)
  {
    for (int v = 0; v < F; ++v)
    {
      EXPECT_NEAR(m[u * F + v], u == 0 && v == 3 ? 0.5 : 0.0, 1e-6) << u << " " << v;
    }
  }
}

TEST(CylindricalExtent, MagnitudesIgnoreTurningAndMirroring)
{
  const int H = 16, A = 32, F = 6;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> image(H * A);
  for (double& x : image)
  {
    x = u(rng);
  }
  const auto m = cw::LowFourierMagnitudes(image, H, A, F);
  auto transformed = [&](auto map)
  {
    std::vector<double> out(H * A);
    for (int h = 0; h < H; ++h)
    {
      for (int a = 0; a < A; ++a)
      {
        const auto [h2, a2] = map(h, a);
        out[h2 * A + a2] = image[h * A + a];
      }
    }
    return cw::LowFourierMagnitudes(out, H, A, F);
  };
  const std::vector<std::vector<float>> others = {
    transformed([&](int h, int a) { return std::make_pair(h, (a + 7) % A); }), // a turn
    transformed([&](int h, int a) { return std::make_pair(h, (A - a) % A); }), // angle mirror
    transformed([&](int h, int a) { return std::make_pair(h, A - 1 - a); }),   // another
    transformed([&](int h, int a) { return std::make_pair(H - 1 - h, a); }),   // height mirror
  };
  for (const auto& o : others)
  {
    ASSERT_EQ(o.size(), m.size());
    for (std::size_t k = 0; k < m.size(); ++k)
    {
      EXPECT_NEAR(o[k], m[k], 1e-5 * (1.0 + m[k])) << k;
    }
  }
  // A change of the image's values is not ignored.
  std::vector<double> changed = image;
  changed[5] += 3.0;
  const auto c = cw::LowFourierMagnitudes(changed, H, A, F);
  double diff = 0.0;
  for (std::size_t k = 0; k < m.size(); ++k)
  {
    diff += std::abs(c[k] - m[k]);
  }
  EXPECT_GT(diff, 1e-3);
}

TEST(CylindricalExtent, OneVoxelFillsOneCell)
{
  const int n = 16;
  // Voxel (12, 8, 3): centre (4.5, 0.5, -4.5) about the grid centre 8.
  const auto image = cw::CylindricalExtentImage({ Voxel(12, 8, 3, n) }, n, 2);
  ASSERT_EQ(image.size(),
    static_cast<std::size_t>(cw::CylindricalExtentHeights * cw::CylindricalExtentAngles));
  const int h = static_cast<int>((-4.5 + 8.0) / n * cw::CylindricalExtentHeights);
  const int a = static_cast<int>(
    std::floor((std::atan2(0.5, 4.5) + Pi) / (2.0 * Pi) * cw::CylindricalExtentAngles + 0.5));
  int filled = 0;
  for (std::size_t k = 0; k < image.size(); ++k)
  {
    filled += image[k] != 0.0 ? 1 : 0;
  }
  EXPECT_EQ(filled, 1);
  EXPECT_DOUBLE_EQ(image[static_cast<std::size_t>(h) * cw::CylindricalExtentAngles + a],
    std::sqrt(4.5 * 4.5 + 0.5 * 0.5) / 8.0);
}

TEST(CylindricalExtent, DescriptorIgnoresFlipsAndATurnExchangesTheAxes)
{
  const int n = 16, F2 = cw::CylindricalExtentFrequencies * cw::CylindricalExtentFrequencies;
  const auto d = cw::ComputeCylindricalExtent(Blob(n, 0, 0), n);
  ASSERT_EQ(d.size(), static_cast<std::size_t>(cw::CylindricalExtentSize));
  for (int flip = 1; flip < 8; ++flip)
  {
    const auto f = cw::ComputeCylindricalExtent(Blob(n, 0, flip), n);
    EXPECT_NEAR(cw::CylindricalExtentDistance(d.data(), f.data()), 0.0, 1e-4) << flip;
  }
  // A quarter turn about z: the z block is the same, the x and y blocks exchange.
  const auto t = cw::ComputeCylindricalExtent(Blob(n, 1, 0), n);
  for (int k = 0; k < F2; ++k)
  {
    EXPECT_NEAR(t[2 * F2 + k], d[2 * F2 + k], 1e-5) << "z " << k;
    EXPECT_NEAR(t[k], d[F2 + k], 1e-5) << "x <- y " << k;
    EXPECT_NEAR(t[F2 + k], d[k], 1e-5) << "y <- x " << k;
  }
  // The distance: 0 to itself, symmetric, positive to another shape.
  const auto other = cw::ComputeCylindricalExtent({ Voxel(2, 2, 2, n), Voxel(13, 2, 2, n) }, n);
  EXPECT_EQ(cw::CylindricalExtentDistance(d.data(), d.data()), 0.0);
  EXPECT_EQ(cw::CylindricalExtentDistance(d.data(), other.data()),
    cw::CylindricalExtentDistance(other.data(), d.data()));
  EXPECT_GT(cw::CylindricalExtentDistance(d.data(), other.data()), 1e-3);
}

TEST(CylindricalExtent, BadInputIsAClearError)
{
  EXPECT_THROW(cw::ComputeCylindricalExtent({}, 16), std::invalid_argument);
  EXPECT_THROW(cw::CylindricalExtentImage({ 0 }, 16, 3), std::invalid_argument);
  EXPECT_THROW(cw::CylindricalExtentImage({ 0 }, 1, 0), std::invalid_argument);
  EXPECT_THROW(cw::LowFourierMagnitudes(std::vector<double>(10), 4, 4, 2), std::invalid_argument);
  EXPECT_THROW(cw::LowFourierMagnitudes(std::vector<double>(16), 4, 4, 3), std::invalid_argument);
}
