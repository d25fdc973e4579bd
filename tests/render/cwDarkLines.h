// The "thin dark strokes" measure of issue 18 (clean lines on scanned data), shared by
// test_clean_lines and test_clean_lines_shared.
//
// A pixel is a thin dark stroke when its luminance (0.299 R + 0.587 G + 0.114 B, 0..255) is
// below the median luminance of the model pixels in the (2 Window + 1)^2 square around it by
// more than Margin: a one- or two-pixel line is a minority of that square, so the median is
// the surface shading beside it, and broad shading (a lit gradient, a wide edge-shadow band)
// is not a stroke. The regions (an ID render: part index per pixel, -1 background) say where
// the strokes are wanted: a pixel counts as "interior" when every pixel within Clearance
// (Euclidean, pixels) holds its own region, i.e. it is farther than Clearance from the
// silhouette and from every part boundary. Silhouette pixels (a model pixel with a background
// 4-neighbour) are counted separately, to check that the outline is still drawn.
//
// With a reference picture (the same scene with every effect off: the surface shading alone),
// a stroke must also be darker than the reference's pixel by more than Margin: the strokes the
// effects drew, not the shading's own dark bands (the narrow facets of a raw staircase, lit at
// a grazing angle, are such bands in the plain picture too). A silhouette pixel is then drawn
// when it is darker than the reference's by more than Margin or by 30 % (a faded line, or one on a
// surface already dark at a grazing angle).
#ifndef cwDarkLines_h
#define cwDarkLines_h

#include "cwIllustrationMath.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace cwtest
{

struct DarkLineMeasure
{
  long ModelPixels = 0;     ///< pixels of any region
  long Interior = 0;        ///< farther than Clearance from any other region
  long DarkInterior = 0;    ///< thin dark strokes among those
  long Silhouette = 0;      ///< model pixels beside the background
  long DarkSilhouette = 0;  ///< thin dark strokes among those
  std::vector<char> IsDark; ///< per pixel, 1 = thin dark stroke
  /// Dark interior strokes over the model's pixels (the share).
  double InteriorShare() const { return ModelPixels ? double(DarkInterior) / ModelPixels : 0.0; }
  double SilhouetteDrawn() const { return Silhouette ? double(DarkSilhouette) / Silhouette : 0.0; }
};

struct DarkLineParameters
{
  int Window = 3;       ///< half-size of the median square, pixels
  double Margin = 40;   ///< luminance below the median that makes a stroke, 0..255
  double Clearance = 2; ///< pixels from the silhouette and part boundaries
};

inline DarkLineMeasure MeasureDarkLines(vtkImageData* image, const cw::PartIdImage& regions,
  vtkImageData* reference = nullptr, const DarkLineParameters& par = {})
{
  DarkLineMeasure m;
  const int w = regions.Width, h = regions.Height;
  const int nc = image->GetNumberOfScalarComponents();
  const auto* px = static_cast<const unsigned char*>(image->GetScalarPointer());
  std::vector<double> lum(size_t(w) * h);
  for (size_t i = 0; i < lum.size(); ++i)
  {
    lum[i] = 0.299 * px[i * nc] + 0.587 * px[i * nc + 1] + 0.114 * px[i * nc + 2];
  }
  std::vector<double> ref;
  if (reference)
  {
    const int rc = reference->GetNumberOfScalarComponents();
    const auto* rp = static_cast<const unsigned char*>(reference->GetScalarPointer());
    ref.resize(lum.size());
    for (size_t i = 0; i < ref.size(); ++i)
    {
      ref[i] = 0.299 * rp[i * rc] + 0.587 * rp[i * rc + 1] + 0.114 * rp[i * rc + 2];
    }
  }
  m.IsDark.assign(lum.size(), 0);
  const int c = static_cast<int>(std::ceil(par.Clearance));
  std::vector<double> window;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const int id = regions.At(x, y);
      if (id < 0)
      {
        continue;
      }
      ++m.ModelPixels;
      window.clear();
      for (int dy = -par.Window; dy <= par.Window; ++dy)
      {
        for (int dx = -par.Window; dx <= par.Window; ++dx)
        {
          const int qx = x + dx, qy = y + dy;
          if (qx >= 0 && qy >= 0 && qx < w && qy < h && regions.At(qx, qy) >= 0)
          {
            window.push_back(lum[size_t(qy) * w + qx]);
          }
        }
      }
      std::nth_element(window.begin(), window.begin() + window.size() / 2, window.end());
      const size_t i = size_t(y) * w + x;
      const bool darkened = ref.empty() || lum[i] < ref[i] - par.Margin || lum[i] < 0.7 * ref[i];
      const bool dark = darkened && lum[i] < window[window.size() / 2] - par.Margin;
      m.IsDark[size_t(y) * w + x] = dark ? 1 : 0;
      bool interior = true;
      for (int dy = -c; dy <= c && interior; ++dy)
      {
        for (int dx = -c; dx <= c; ++dx)
        {
          if (dx * dx + dy * dy > par.Clearance * par.Clearance)
          {
            continue;
          }
          const int qx = x + dx, qy = y + dy;
          if (qx < 0 || qy < 0 || qx >= w || qy >= h || regions.At(qx, qy) != id)
          {
            interior = false;
            break;
          }
        }
      }
      bool silhouette = false;
      const int nx[4] = { 1, -1, 0, 0 }, ny[4] = { 0, 0, 1, -1 };
      for (int k = 0; k < 4; ++k)
      {
        const int qx = x + nx[k], qy = y + ny[k];
        silhouette = silhouette || qx < 0 || qy < 0 || qx >= w || qy >= h || regions.At(qx, qy) < 0;
      }
      m.Interior += interior ? 1 : 0;
      m.DarkInterior += interior && dark ? 1 : 0;
      m.Silhouette += silhouette ? 1 : 0;
      m.DarkSilhouette += silhouette && (ref.empty() ? dark : darkened) ? 1 : 0;
    }
  }
  return m;
}

/// The picture with the interior strokes in red, for looking at what the measure counts.
inline vtkSmartPointer<vtkImageData> MarkDarkLines(vtkImageData* image,
  const cw::PartIdImage& regions, const DarkLineMeasure& m, double clearance = 2)
{
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(image);
  const int nc = out->GetNumberOfScalarComponents();
  auto* px = static_cast<unsigned char*>(out->GetScalarPointer());
  const int w = regions.Width, h = regions.Height, c = static_cast<int>(std::ceil(clearance));
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const size_t i = size_t(y) * w + x;
      if (!m.IsDark[i])
      {
        continue;
      }
      bool interior = true;
      for (int dy = -c; dy <= c; ++dy)
      {
        for (int dx = -c; dx <= c; ++dx)
        {
          const int qx = x + dx, qy = y + dy;
          if (dx * dx + dy * dy <= clearance * clearance &&
            (qx < 0 || qy < 0 || qx >= w || qy >= h || regions.At(qx, qy) != regions.At(x, y)))
          {
            interior = false;
          }
        }
      }
      if (interior)
      {
        px[i * nc] = 255;
        px[i * nc + 1] = 0;
        px[i * nc + 2] = 0;
      }
    }
  }
  return out;
}

} // namespace cwtest

#endif
