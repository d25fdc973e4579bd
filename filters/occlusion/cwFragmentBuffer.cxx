#include "cwFragmentBuffer.h"

#include "cwCancelPoll.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

namespace cw
{
namespace
{
struct Vec3
{
  double X, Y, Z;
};

Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { a.X - b.X, a.Y - b.Y, a.Z - b.Z };
}
double Dot(const Vec3& a, const Vec3& b)
{
  return a.X * b.X + a.Y * b.Y + a.Z * b.Z;
}
Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X };
}
Vec3 Normalized(const Vec3& a)
{
  const double n = std::sqrt(Dot(a, a));
  return n > 0.0 ? Vec3{ a.X / n, a.Y / n, a.Z / n } : a;
}

/// vtkCamera's view frame: Forward from the position to the focal point, Right = Forward x
/// ViewUp (vtkPerspectiveTransform::SetupCamera's "sideways"), Up orthogonalized.
struct ViewFrame
{
  Vec3 Position, Forward, Right, Up;
  double Tan = 1.0, Aspect = 1.0;
  int Width = 1, Height = 1;

  /// View coordinates (x, y along Right, Up; w the depth along Forward).
  Vec3 ToView(const std::array<double, 3>& p) const
  {
    const Vec3 d = Sub({ p[0], p[1], p[2] }, this->Position);
    return { Dot(d, this->Right), Dot(d, this->Up), Dot(d, this->Forward) };
  }
  /// Window coordinates of a view point with w > 0: pixel i's centre at i + 0.5, rows from
  /// the bottom (OpenGL's viewport transform of VTK's projection).
  void ToWindow(const Vec3& v, float& x, float& y) const
  {
    x = static_cast<float>((v.X / (v.Z * this->Tan * this->Aspect) + 1.0) * 0.5 * this->Width);
    y = static_cast<float>((v.Y / (v.Z * this->Tan) + 1.0) * 0.5 * this->Height);
  }
};

/// A vertex on screen: window x, y and q = 1 / w (affine in screen space).
struct ScreenVertex
{
  float X, Y, Q;
};

/// v as an int clamped to [-1, size].
int Index(double v, int size)
{
  return static_cast<int>(std::clamp(v, -1.0, static_cast<double>(size)));
}

struct Fragment
{
  int Pixel;
  int Part;
  float Depth;
};

/// Rasterizes parts' triangles into the rows [Row0, Row1): per part, a scratch depth image of
/// the band keeps the nearest depth per pixel; the part's covered pixels become fragments.
class BandRasterizer
{
public:
  BandRasterizer(int width, int row0, int row1)
    : W(width)
    , Row0(row0)
    , Row1(row1)
    , Scratch(static_cast<size_t>(width) * (row1 - row0), std::numeric_limits<float>::infinity())
  {
  }

  void Triangle(ScreenVertex a, ScreenVertex b, ScreenVertex c)
  {
    if (!(std::isfinite(a.X) && std::isfinite(a.Y) && std::isfinite(b.X) && std::isfinite(b.Y) &&
          std::isfinite(c.X) && std::isfinite(c.Y)))
    {
      return;
    }
    const double ymin = std::min({ a.Y, b.Y, c.Y }), ymax = std::max({ a.Y, b.Y, c.Y });
    // Rows whose centre j + 0.5 lies in [ymin, ymax].
    // (Clamped in double first: a vertex far off screen must not overflow the int.)
    const int j0 = std::max(this->Row0, Index(std::ceil(ymin - 0.5), this->Row1));
    const int j1 = std::min(this->Row1 - 1, Index(std::floor(ymax - 0.5), this->Row1));
    if (j0 > j1)
    {
      return;
    }
    const double xmin = std::min({ a.X, b.X, c.X }), xmax = std::max({ a.X, b.X, c.X });
    const int i0 = std::max(0, Index(std::ceil(xmin - 0.5), this->W));
    const int i1 = std::min(this->W - 1, Index(std::floor(xmax - 0.5), this->W));
    if (i0 > i1)
    {
      return;
    }
    double area = (static_cast<double>(b.X) - a.X) * (static_cast<double>(c.Y) - a.Y) -
      (static_cast<double>(c.X) - a.X) * (static_cast<double>(b.Y) - a.Y);
    if (area == 0.0 || !std::isfinite(area))
    {
      return; // edge-on: OpenGL draws nothing
    }
    if (area < 0.0)
    {
      std::swap(b, c);
      area = -area;
    }
    const ScreenVertex v[3] = { a, b, c };
    // Edge k runs from v[k+1] to v[k+2] (opposite v[k]); inside where its function > 0.
    // Each edge function is evaluated from its endpoints in a canonical order and negated as
    // needed, so two triangles sharing an edge see exactly opposite values, and the top-left
    // rule gives a pixel centre on the edge to exactly one of them.
    struct Edge
    {
      double Ax, Ay, Dx, Dy, Sign;
      bool Owns; ///< a centre exactly on the edge is inside (top or left edge)
    } e[3];
    for (int k = 0; k < 3; ++k)
    {
      const ScreenVertex& p = v[(k + 1) % 3];
      const ScreenVertex& q = v[(k + 2) % 3];
      const bool ordered = p.X < q.X || (p.X == q.X && p.Y < q.Y);
      const ScreenVertex& s = ordered ? p : q;
      const ScreenVertex& t = ordered ? q : p;
      e[k].Ax = s.X;
      e[k].Ay = s.Y;
      e[k].Dx = static_cast<double>(t.X) - s.X;
      e[k].Dy = static_cast<double>(t.Y) - s.Y;
      e[k].Sign = ordered ? 1.0 : -1.0;
      const double dx = static_cast<double>(q.X) - p.X, dy = static_cast<double>(q.Y) - p.Y;
      // Counter-clockwise, rows upwards: a left edge runs down, a top edge runs to -x.
      e[k].Owns = dy < 0.0 || (dy == 0.0 && dx < 0.0);
    }
    const double inv = 1.0 / area;
    for (int j = j0; j <= j1; ++j)
    {
      const double py = j + 0.5;
      float* row = &this->Scratch[static_cast<size_t>(j - this->Row0) * this->W];
      for (int i = i0; i <= i1; ++i)
      {
        const double px = i + 0.5;
        double f[3];
        bool inside = true;
        for (int k = 0; k < 3 && inside; ++k)
        {
          f[k] = e[k].Sign * (e[k].Dx * (py - e[k].Ay) - e[k].Dy * (px - e[k].Ax));
          inside = f[k] > 0.0 || (f[k] == 0.0 && e[k].Owns);
        }
        if (!inside)
        {
          continue;
        }
        const double q = (f[0] * v[0].Q + f[1] * v[1].Q + f[2] * v[2].Q) * inv;
        if (!(q > 0.0))
        {
          continue;
        }
        const float depth = static_cast<float>(1.0 / q);
        float& d = row[i];
        if (depth < d)
        {
          if (d == std::numeric_limits<float>::infinity())
          {
            this->Touched.push_back(static_cast<int>(&d - this->Scratch.data()));
          }
          d = depth;
        }
      }
    }
  }

  /// The current part's covered pixels become fragments; the scratch image is cleared.
  void EndPart(int part, std::vector<Fragment>& out)
  {
    const int base = this->Row0 * this->W;
    for (int k : this->Touched)
    {
      out.push_back({ base + k, part, this->Scratch[k] });
      this->Scratch[k] = std::numeric_limits<float>::infinity();
    }
    this->Touched.clear();
  }

  int Row0Of() const { return this->Row0; }
  int Row1Of() const { return this->Row1; }

private:
  int W, Row0, Row1;
  std::vector<float> Scratch;
  std::vector<int> Touched;
};

struct ProjectedPart
{
  std::vector<ScreenVertex> Vertices;
  std::vector<Vec3> View;      ///< view coordinates, for the triangles crossing the near plane
  std::vector<float> RowRange; ///< per triangle: min and max window y, NaN for none
};
} // namespace

FragmentBuffer::FragmentBuffer(const std::vector<RasterMesh>& parts, const CameraParameters& camera,
  const FragmentBufferParameters& parameters)
  : W(std::max(1, parameters.Width))
  , H(std::max(1, parameters.Height))
  , Parts(static_cast<int>(parts.size()))
{
  ViewFrame frame;
  frame.Position = { camera.Position[0], camera.Position[1], camera.Position[2] };
  const Vec3 focal{ camera.FocalPoint[0], camera.FocalPoint[1], camera.FocalPoint[2] };
  frame.Forward = Normalized(Sub(focal, frame.Position));
  frame.Right =
    Normalized(Cross(frame.Forward, { camera.ViewUp[0], camera.ViewUp[1], camera.ViewUp[2] }));
  frame.Up = Cross(frame.Right, frame.Forward);
  frame.Tan = std::tan(0.5 * camera.ViewAngle * M_PI / 180.0);
  frame.Aspect = static_cast<double>(this->W) / this->H;
  frame.Width = this->W;
  frame.Height = this->H;

  unsigned threads = parameters.Threads > 0 ? static_cast<unsigned>(parameters.Threads)
                                            : std::max(1u, std::thread::hardware_concurrency());
  auto parallel = [threads](size_t count, auto&& body)
  {
    std::atomic<size_t> next(0);
    auto work = [&]()
    {
      for (size_t k = next++; k < count; k = next++)
      {
        body(k);
      }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads && t < count; ++t)
    {
      pool.emplace_back(work);
    }
    work();
    for (auto& t : pool)
    {
      t.join();
    }
  };

  // Cancellation: the workers poll and stop; the calling thread throws after the join.
  std::atomic<bool> stop(false);
  auto stopped = [&]()
  {
    if (stop.load(std::memory_order_relaxed))
    {
      return true;
    }
    if (CancelRequested(parameters.Cancel, "fragments"))
    {
      stop.store(true, std::memory_order_relaxed);
      return true;
    }
    return false;
  };
  auto throwIfStopped = [&]()
  {
    if (stop.load())
    {
      CancelFlag::Throw("fragments");
    }
  };

  // Vertices to view and window coordinates, per part; the far extent for the near plane.
  std::vector<ProjectedPart> projected(parts.size());
  std::vector<double> farthest(parts.size(), 0.0);
  parallel(parts.size(),
    [&](size_t p)
    {
      if (stopped())
      {
        return;
      }
      ProjectedPart& out = projected[p];
      out.View.resize(parts[p].Points.size());
      for (size_t k = 0; k < parts[p].Points.size(); ++k)
      {
        out.View[k] = frame.ToView(parts[p].Points[k]);
        farthest[p] = std::max(farthest[p], out.View[k].Z);
      }
    });
  double far = 0.0;
  for (double f : farthest)
  {
    far = std::max(far, f);
  }
  const double near = 0.001 * far;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  throwIfStopped();
  parallel(parts.size(),
    [&](size_t p)
    {
      if (stopped())
      {
        return;
      }
      ProjectedPart& out = projected[p];
      out.Vertices.resize(out.View.size());
      for (size_t k = 0; k < out.View.size(); ++k)
      {
        ScreenVertex& s = out.Vertices[k];
        if (out.View[k].Z >= near)
        {
          frame.ToWindow(out.View[k], s.X, s.Y);
          s.Q = static_cast<float>(1.0 / out.View[k].Z);
        }
        else
        {
          s = { nan, nan, 0.0f };
        }
      }
      const auto& tris = parts[p].Triangles;
      out.RowRange.resize(2 * tris.size());
      const int np = static_cast<int>(out.View.size());
      for (size_t t = 0; t < tris.size(); ++t)
      {
        float lo = nan, hi = nan;
        const auto& tri = tris[t];
        if (tri[0] >= 0 && tri[1] >= 0 && tri[2] >= 0 && tri[0] < np && tri[1] < np && tri[2] < np)
        {
          const ScreenVertex &a = out.Vertices[tri[0]], &b = out.Vertices[tri[1]],
                             &c = out.Vertices[tri[2]];
          if (a.Q > 0 && b.Q > 0 && c.Q > 0)
          {
            lo = std::min({ a.Y, b.Y, c.Y });
            hi = std::max({ a.Y, b.Y, c.Y });
          }
          else if (out.View[tri[0]].Z >= near || out.View[tri[1]].Z >= near ||
            out.View[tri[2]].Z >= near)
          {
            lo = -std::numeric_limits<float>::infinity(); // crosses the near plane: every band
            hi = std::numeric_limits<float>::infinity();
          }
        }
        out.RowRange[2 * t] = lo;
        out.RowRange[2 * t + 1] = hi;
      }
    });

  throwIfStopped();
  // Bands of rows, a few per thread so that uneven bands balance.
  const int bands = std::min(this->H, static_cast<int>(4 * threads));
  std::vector<std::vector<Fragment>> fragments(bands);
  parallel(static_cast<size_t>(bands),
    [&](size_t band)
    {
      const int row0 = static_cast<int>(band * this->H / bands);
      const int row1 = static_cast<int>((band + 1) * this->H / bands);
      BandRasterizer raster(this->W, row0, row1);
      const float lo = row0 - 0.5f, hi = row1 + 0.5f;
      for (size_t p = 0; p < parts.size(); ++p)
      {
        if (stopped())
        {
          return;
        }
        const ProjectedPart& pp = projected[p];
        const auto& tris = parts[p].Triangles;
        for (size_t t = 0; t < tris.size(); ++t)
        {
          if (t % 8192 == 8191 && stopped())
          {
            return;
          }
          const float ylo = pp.RowRange[2 * t], yhi = pp.RowRange[2 * t + 1];
          if (!(yhi >= lo && ylo <= hi))
          {
            continue; // NaN (no triangle) fails too
          }
          const auto& tri = tris[t];
          if (std::isfinite(ylo))
          {
            raster.Triangle(pp.Vertices[tri[0]], pp.Vertices[tri[1]], pp.Vertices[tri[2]]);
            continue;
          }
          // Clipped at the near plane (Sutherland-Hodgman against w >= near), then fanned.
          Vec3 in[3] = { pp.View[tri[0]], pp.View[tri[1]], pp.View[tri[2]] };
          std::vector<Vec3> poly;
          for (int k = 0; k < 3; ++k)
          {
            const Vec3& a = in[k];
            const Vec3& b = in[(k + 1) % 3];
            const bool ina = a.Z >= near, inb = b.Z >= near;
            if (ina)
            {
              poly.push_back(a);
            }
            if (ina != inb)
            {
              const double s = (near - a.Z) / (b.Z - a.Z);
              poly.push_back({ a.X + s * (b.X - a.X), a.Y + s * (b.Y - a.Y), near });
            }
          }
          std::vector<ScreenVertex> sv(poly.size());
          for (size_t k = 0; k < poly.size(); ++k)
          {
            frame.ToWindow(poly[k], sv[k].X, sv[k].Y);
            sv[k].Q = static_cast<float>(1.0 / poly[k].Z);
          }
          for (size_t k = 2; k < sv.size(); ++k)
          {
            raster.Triangle(sv[0], sv[k - 1], sv[k]);
          }
        }
        raster.EndPart(static_cast<int>(p), fragments[band]);
      }
    });

  throwIfStopped();
  // Compressed rows: per pixel its fragments, nearest first (ties to the lower part index,
  // as the first-drawn actor wins a depth tie in OpenGL's GL_LESS).
  const size_t pixels = static_cast<size_t>(this->W) * this->H;
  this->Offsets.assign(pixels + 1, 0);
  size_t total = 0;
  for (const auto& band : fragments)
  {
    total += band.size();
    for (const Fragment& f : band)
    {
      ++this->Offsets[f.Pixel + 1];
    }
  }
  for (size_t k = 0; k < pixels; ++k)
  {
    this->Offsets[k + 1] += this->Offsets[k];
  }
  this->PartOf.resize(total);
  this->Depth.resize(total);
  std::vector<size_t> fill(this->Offsets.begin(), this->Offsets.end() - 1);
  for (const auto& band : fragments)
  {
    for (const Fragment& f : band)
    {
      const size_t at = fill[f.Pixel]++;
      this->PartOf[at] = f.Part;
      this->Depth[at] = f.Depth;
    }
  }
  for (size_t k = 0; k < pixels; ++k)
  {
    // Insertion sort: a pixel holds a handful of fragments.
    for (size_t a = this->Offsets[k] + 1; a < this->Offsets[k + 1]; ++a)
    {
      const int part = this->PartOf[a];
      const float depth = this->Depth[a];
      size_t b = a;
      while (b > this->Offsets[k] &&
        (this->Depth[b - 1] > depth || (this->Depth[b - 1] == depth && this->PartOf[b - 1] > part)))
      {
        this->PartOf[b] = this->PartOf[b - 1];
        this->Depth[b] = this->Depth[b - 1];
        --b;
      }
      this->PartOf[b] = part;
      this->Depth[b] = depth;
    }
  }
}

PartIndexImage FragmentBuffer::Render(const std::vector<char>& drawn) const
{
  PartIndexImage image;
  image.Width = this->W;
  image.Height = this->H;
  const size_t pixels = static_cast<size_t>(this->W) * this->H;
  image.Ids.assign(pixels, -1);
  if (this->Offsets.empty())
  {
    return image;
  }
  for (size_t k = 0; k < pixels; ++k)
  {
    for (size_t f = this->Offsets[k]; f < this->Offsets[k + 1]; ++f)
    {
      const int p = this->PartOf[f];
      if (p < static_cast<int>(drawn.size()) && drawn[p])
      {
        image.Ids[k] = p;
        break;
      }
    }
  }
  return image;
}

std::vector<long> FragmentBuffer::CoveredPixels() const
{
  std::vector<long> counts(static_cast<size_t>(this->Parts), 0);
  for (int p : this->PartOf)
  {
    ++counts[p];
  }
  return counts;
}

FragmentVisibility::FragmentVisibility(FragmentBuffer buffer)
  : B(std::move(buffer))
{
}

FragmentVisibility::FragmentVisibility(const std::vector<RasterMesh>& parts,
  const CameraParameters& camera, const FragmentBufferParameters& parameters)
  : B(parts, camera, parameters)
{
}

int FragmentVisibility::NumberOfParts() const
{
  return this->B.NumberOfParts();
}

PartIndexImage FragmentVisibility::Render(const std::vector<int>& parts)
{
  std::vector<char> drawn(static_cast<size_t>(this->B.NumberOfParts()), 0);
  for (int p : parts)
  {
    if (p >= 0 && p < this->B.NumberOfParts())
    {
      drawn[p] = 1;
    }
  }
  return this->B.Render(drawn);
}

std::vector<long> FragmentVisibility::AlonePixelCounts()
{
  return this->B.CoveredPixels();
}

} // namespace cw
